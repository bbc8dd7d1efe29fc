# window/: the live window of `adlayer view` (docs/window.md): the SDL loop (view.cpp) and
# the control panel (controls_panel.cpp). It runs app's session (Run, the Lua API) and
# shows its pictures, drawn by render/; render/ knows nothing of it. Optional: built when
# SDL2 (libsdl2-dev) is found; app/ links it then (the target adl_window exists).
option(ADL_WITH_SDL "build adlayer view when SDL2 is found" ON)
if(ADL_WITH_SDL)
  pkg_check_modules(SDL2 QUIET IMPORTED_TARGET sdl2)
endif()
if(SDL2_FOUND)
  add_library(adl_window STATIC view.cpp controls_panel.cpp)
  target_link_libraries(adl_window PRIVATE adl_session adl_pictures adl_render PkgConfig::SDL2)
else()
  message(STATUS "adlayer view is left out (needs SDL2 from libsdl2-dev)")
endif()
