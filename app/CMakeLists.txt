pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)
file(GLOB ADL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ADL_APP_SOURCES EXCLUDE REGEX "/frames\\.cpp$")
add_executable(adlayer ${ADL_APP_SOURCES})
# readline's pkg-config adds _XOPEN_SOURCE: keep it PRIVATE (toolchain.md).
target_link_libraries(adlayer PRIVATE adl_solver PkgConfig::LUA PkgConfig::READLINE)
if(TARGET adl_frames)
  # app/frames.cpp is built once, as adl_frames (see the render block of the top CMakeLists).
  target_link_libraries(adlayer PRIVATE adl_frames adl_render)
endif()
# The binary sits at the top of the build tree so the README commands can call build/adlayer.
set_target_properties(adlayer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# adlayer view (docs/window.md): optional, needs SDL2 (libsdl2-dev) and the renderer.
option(ADL_WITH_SDL "build adlayer view when SDL2 is found" ON)
if(ADL_WITH_SDL)
  pkg_check_modules(SDL2 QUIET IMPORTED_TARGET sdl2)
endif()
if(TARGET adl_frames AND SDL2_FOUND)
  target_link_libraries(adlayer PRIVATE PkgConfig::SDL2)
  target_compile_definitions(adlayer PRIVATE ADL_HAVE_SDL=1)
else()
  message(STATUS "adlayer view is left out (needs SDL2 from libsdl2-dev and the renderer)")
endif()
