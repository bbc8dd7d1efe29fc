# The libFuzzer build (clang, -fsanitize=fuzzer,address,undefined), configured by the
# main build as an external project when clang++ is installed.
cmake_minimum_required(VERSION 3.20)
project(adlayer_fuzz C CXX)
set(CMAKE_CXX_STANDARD 17)
set(ADL_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(PkgConfig REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)
file(GLOB core CONFIGURE_DEPENDS ${ADL_ROOT}/solver/core/*.cpp ${ADL_ROOT}/solver/numerics/*.cpp
     ${ADL_ROOT}/solver/physics/*.cpp
     ${ADL_ROOT}/solver/io/*.cpp ${ADL_ROOT}/solver/fd/*.cpp ${ADL_ROOT}/solver/grid/*.cpp
     ${ADL_ROOT}/solver/sph/*.cpp ${ADL_ROOT}/solver/sph2d/*.cpp ${ADL_ROOT}/solver/linear/*.cpp)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.3 REQUIRED CONFIG)
# The session (Run, the Lua API, its pictures) with what it draws with; the sandbox never
# draws (frame() and movie_start() are disabled there).
file(GLOB session CONFIGURE_DEPENDS ${ADL_ROOT}/app/session/*.cpp ${ADL_ROOT}/app/pictures/*.cpp
     ${ADL_ROOT}/render/*.cpp)
# render/colormap.cpp's data, generated as in the main build (cmake/colormaps.py)
find_program(ADL_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated)
execute_process(COMMAND ${ADL_SYSTEM_PYTHON} ${ADL_ROOT}/cmake/colormaps.py
                        ${CMAKE_BINARY_DIR}/generated/colormap_data.inc
                RESULT_VARIABLE adl_colormaps_rc)
if(NOT adl_colormaps_rc EQUAL 0)
  message(FATAL_ERROR "colour maps: /usr/bin/python3 with matplotlib is needed")
endif()
set(flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
# The solvers and io once, for both targets.
add_library(fuzz_core OBJECT ${core})
target_include_directories(fuzz_core PUBLIC ${ADL_ROOT})
target_compile_definitions(fuzz_core PUBLIC ADL_VERSION="fuzz")
target_compile_options(fuzz_core PRIVATE -O1 -g ${flags})
target_link_libraries(fuzz_core PUBLIC hdf5::hdf5_cpp hdf5::hdf5 PkgConfig::FFTW3 Eigen3::Eigen)
add_executable(fuzz_console fuzz_console.cpp $<TARGET_OBJECTS:fuzz_core> ${session} ${ADL_ROOT}/app/cli.cpp)
target_include_directories(fuzz_console PRIVATE ${ADL_ROOT} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(fuzz_console PRIVATE ADL_VERSION="fuzz" GL_GLEXT_PROTOTYPES)
target_compile_options(fuzz_console PRIVATE -O1 -g ${flags})
target_link_options(fuzz_console PRIVATE ${flags})
target_link_libraries(fuzz_console PRIVATE hdf5::hdf5_cpp hdf5::hdf5 PkgConfig::FFTW3 PkgConfig::LUA
                      PkgConfig::IMGUI PkgConfig::OSMESA PkgConfig::STB Threads::Threads)

# The snapshot reader and the solvers' restore on hostile files (issue 20).
add_executable(fuzz_snapshot fuzz_snapshot.cpp $<TARGET_OBJECTS:fuzz_core>)
target_include_directories(fuzz_snapshot PRIVATE ${ADL_ROOT})
target_compile_definitions(fuzz_snapshot PRIVATE ADL_VERSION="fuzz")
target_compile_options(fuzz_snapshot PRIVATE -O1 -g ${flags})
target_link_options(fuzz_snapshot PRIVATE ${flags})
target_link_libraries(fuzz_snapshot PRIVATE hdf5::hdf5_cpp hdf5::hdf5 PkgConfig::FFTW3 Threads::Threads)

# The command line and the parameter parser (issue 20): every command's CLI11 options parsed
# as adlayer parses them (app/commands, app/sweep, window: linked for their options only, no
# runner is run), the shared run options, Params::assign, parse_time and the number parsers.
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)
find_package(CLI11 CONFIG REQUIRED)
file(GLOB commands CONFIGURE_DEPENDS ${ADL_ROOT}/app/commands/*.cpp ${ADL_ROOT}/app/sweep/*.cpp
     ${ADL_ROOT}/window/*.cpp)
add_executable(fuzz_cli fuzz_cli.cpp $<TARGET_OBJECTS:fuzz_core> ${session} ${commands}
               ${ADL_ROOT}/app/cli.cpp)
target_include_directories(fuzz_cli PRIVATE ${ADL_ROOT} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(fuzz_cli PRIVATE ADL_VERSION="fuzz" GL_GLEXT_PROTOTYPES
                           ADL_GIT_COMMIT="fuzz" ADL_BUILD_TYPE="fuzz" ADL_MESA_VERSION="fuzz")
target_compile_options(fuzz_cli PRIVATE -O1 -g ${flags})
target_link_options(fuzz_cli PRIVATE ${flags})
target_link_libraries(fuzz_cli PRIVATE hdf5::hdf5_cpp hdf5::hdf5 PkgConfig::FFTW3 PkgConfig::LUA
                      PkgConfig::IMGUI PkgConfig::OSMESA PkgConfig::STB PkgConfig::SDL2
                      CLI11::CLI11 Threads::Threads)
target_link_libraries(fuzz_cli PRIVATE PkgConfig::READLINE)  # link only (toolchain.md)
