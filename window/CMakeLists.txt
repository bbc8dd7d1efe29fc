# window/: the live window of `adlayer view` (docs/window.md): the SDL loop (view.cpp), the
# control panel (controls_panel.cpp), the SDL window and its letterbox (screen.cpp), the
# banners (overlay.cpp), the time slider's frames (frame_history.cpp), PNGs and movies
# (view_outputs.cpp), the layout and its renderers (window_fit.cpp). It runs app's session (Run, the Lua API) and shows its pictures,
# drawn by render/; render/ knows nothing of it. SDL2 from libsdl2-dev (scripts/setup.sh).
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
add_library(adl_window STATIC view.cpp controls_panel.cpp screen.cpp overlay.cpp frame_history.cpp
            view_outputs.cpp window_fit.cpp)
target_link_libraries(adl_window PRIVATE adl_session adl_pictures adl_render PkgConfig::SDL2)
