pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

# app/pictures/: solver output -> render::FrameData, the paper's figures, the picture
# outputs of the run commands (a library of its own: tests/render/test_render_frames).
file(GLOB ADL_PICTURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pictures/*.cpp)
add_library(adl_pictures STATIC ${ADL_PICTURES_SOURCES})
target_link_libraries(adl_pictures PUBLIC adl_core adl_sph adl_render)

# app/cli.cpp: the command-line options of the commands; the session reads times with it.
add_library(adl_cli STATIC cli.cpp)
target_link_libraries(adl_cli PUBLIC adl_core PRIVATE adl_render)

# app/session/: Run (solvers, callbacks, log, snapshots), its pictures and the Lua API.
file(GLOB ADL_SESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp)
add_library(adl_session STATIC ${ADL_SESSION_SOURCES})
target_link_libraries(adl_session PUBLIC adl_solver adl_pictures adl_cli PRIVATE PkgConfig::LUA)

# The program: main.cpp and the commands (app/commands/cmd_*.cpp register themselves).
file(GLOB ADL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(adlayer main.cpp ${ADL_COMMAND_SOURCES})
# readline's pkg-config adds _XOPEN_SOURCE: keep it PRIVATE (toolchain.md).
target_link_libraries(adlayer PRIVATE adl_session adl_pictures adl_cli adl_render adl_solver
                      PkgConfig::READLINE)
# The binary sits at the top of the build tree so the README commands can call build/adlayer.
set_target_properties(adlayer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# adlayer view (docs/window.md)
target_link_libraries(adlayer PRIVATE adl_window)
# adlayer linear: the layer's linear theory (solver/linear, docs/linear.md)
target_link_libraries(adlayer PRIVATE adl_linear)
