pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)

# app/pictures/: solver output -> render::FrameData, the paper's figures, the picture
# outputs of the run commands (a library of its own: tests/render/test_render_frames).
file(GLOB ADL_PICTURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pictures/*.cpp)
add_library(adl_pictures STATIC ${ADL_PICTURES_SOURCES})
target_link_libraries(adl_pictures PUBLIC adl_core adl_sph adl_sph2d adl_render)

# app/cli.cpp: the command-line options of the commands; the session reads times with it.
# CLI11 (Debian libcli11-dev, header-only) parses every command's options.
find_package(CLI11 CONFIG REQUIRED)
add_library(adl_cli STATIC cli.cpp)
target_link_libraries(adl_cli PUBLIC adl_core CLI11::CLI11 PRIVATE adl_render)

# app/session/: Run (solvers, callbacks, log, snapshots), its pictures and the Lua API.
file(GLOB ADL_SESSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp)
add_library(adl_session STATIC ${ADL_SESSION_SOURCES})
target_link_libraries(adl_session PUBLIC adl_solver adl_pictures adl_cli PRIVATE PkgConfig::LUA)

# The program: main.cpp and the commands (app/commands/cmd_*.cpp register themselves).
file(GLOB ADL_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
add_executable(adlayer main.cpp ${ADL_COMMAND_SOURCES})
# adlayer --version: the git commit and build type at configure time, Mesa's version from
# pkg-config (app/commands/version_info.cpp reads the other libraries' from their headers).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE ADL_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE ADL_GIT_RESULT)
if(NOT ADL_GIT_RESULT EQUAL 0 OR ADL_GIT_COMMIT STREQUAL "")
  set(ADL_GIT_COMMIT "unknown")
endif()
set(ADL_BUILD_TYPE_NAME "${CMAKE_BUILD_TYPE}")
if(ADL_BUILD_TYPE_NAME STREQUAL "")
  set(ADL_BUILD_TYPE_NAME "none")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/commands/version_info.cpp PROPERTIES
  COMPILE_DEFINITIONS "ADL_GIT_COMMIT=\"${ADL_GIT_COMMIT}\";ADL_BUILD_TYPE=\"${ADL_BUILD_TYPE_NAME}\";ADL_MESA_VERSION=\"${OSMESA_VERSION}\"")
target_link_libraries(adlayer PRIVATE PkgConfig::LUA)
# readline's pkg-config adds _XOPEN_SOURCE: keep it PRIVATE (toolchain.md).
target_link_libraries(adlayer PRIVATE adl_session adl_pictures adl_cli adl_render adl_solver
                      PkgConfig::READLINE)
# The binary sits at the top of the build tree so the README commands can call build/adlayer.
set_target_properties(adlayer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# adlayer view (docs/window.md)
target_link_libraries(adlayer PRIVATE adl_window)
# adlayer linear: the layer's linear theory (solver/linear, docs/linear.md)
target_link_libraries(adlayer PRIVATE adl_linear)
