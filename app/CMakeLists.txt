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
  target_compile_definitions(adlayer PRIVATE ADL_HAVE_RENDER=1)
endif()
# The binary sits at the top of the build tree so the README commands can call build/adlayer.
set_target_properties(adlayer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
