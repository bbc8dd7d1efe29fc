cmake_minimum_required(VERSION 3.20)
project(adlayer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# ASan + UBSan (scripts/sanitize.sh builds it in build-asan/ and runs the suite with
# scripts/sanitizers.supp for the leaks inside libOSMesa/llvmpipe and libdbus; docs/testing.md)
option(ADL_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer (-O1 -g)" OFF)
if(ADL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)

# --- solver/: physics only, no graphics --------------------------------------
# adl_core: units, parameters, norms, numerics, io, physics, finite differences.
# adl_sph, adl_grid: the two dynamic solvers, each its own library.
# adl_solver: all of them.
file(GLOB ADL_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/solver/core/*.cpp ${CMAKE_SOURCE_DIR}/solver/numerics/*.cpp
     ${CMAKE_SOURCE_DIR}/solver/physics/*.cpp
     ${CMAKE_SOURCE_DIR}/solver/io/*.cpp ${CMAKE_SOURCE_DIR}/solver/fd/*.cpp
     # every module's section of the one parameter table
     ${CMAKE_SOURCE_DIR}/solver/*/params.cpp)
list(FILTER ADL_CORE_SOURCES EXCLUDE REGEX "/atomic_file\\.cpp$")
# adl_files: write to a temporary, commit by rename (every writer: solver/io and render/)
add_library(adl_files STATIC ${CMAKE_SOURCE_DIR}/solver/io/atomic_file.cpp)
target_include_directories(adl_files PUBLIC ${CMAKE_SOURCE_DIR})
add_library(adl_core STATIC ${ADL_CORE_SOURCES})
target_include_directories(adl_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(adl_core PUBLIC adl_files hdf5::hdf5_cpp hdf5::hdf5)
target_compile_definitions(adl_core PUBLIC ADL_VERSION="${PROJECT_VERSION}")
add_library(adl_solver INTERFACE)
target_link_libraries(adl_solver INTERFACE adl_core)
# FFTW3 (the 2D layer's periodic self-gravity, solver/sph2d/) and Eigen (the linear theory's
# eigenproblem, solver/linear/; the 2D implicit drift's sparse solve)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Eigen3 3.3 REQUIRED CONFIG)
foreach(module sph grid sph2d linear)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/${module}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/params\\.cpp$")  # in adl_core
  if(sources)
    add_library(adl_${module} STATIC ${sources})
    target_link_libraries(adl_${module} PUBLIC adl_core)
    target_link_libraries(adl_solver INTERFACE adl_${module})
  else()
    add_library(adl_${module} INTERFACE)
    target_link_libraries(adl_${module} INTERFACE adl_core)
  endif()
endforeach()

function(adl_module_link module)
  get_target_property(type adl_${module} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_link_libraries(adl_${module} INTERFACE ${ARGN})
  else()
    target_link_libraries(adl_${module} PUBLIC ${ARGN})
  endif()
endfunction()
adl_module_link(sph2d adl_linear PkgConfig::FFTW3 Eigen3::Eigen)  # the eigenmode seed
adl_module_link(linear Eigen3::Eigen)

# OpenMP on the SPH's per-particle (gather) loops; each particle's sum keeps its order, so
# results are bit-identical for any thread count (parameter sph_threads, default 1).
option(ADL_OPENMP "OpenMP on the SPH particle loops" ON)
if(ADL_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    foreach(module sph sph2d)
      adl_module_link(${module} OpenMP::OpenMP_CXX)
      get_target_property(type adl_${module} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        target_compile_definitions(adl_${module} PUBLIC ADL_HAVE_OPENMP)
      endif()
    endforeach()
  endif()
endif()

# --- render/: drawing only, knows no physics ---------------------------------
file(GLOB_RECURSE ADL_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/render/*.cpp)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_library(adl_render STATIC ${ADL_RENDER_SOURCES})
# Colour map data from matplotlib (python3-matplotlib), generated at configure time.
find_program(ADL_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/generated)
execute_process(COMMAND ${ADL_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/cmake/colormaps.py
                        ${CMAKE_BINARY_DIR}/generated/colormap_data.inc
                RESULT_VARIABLE adl_colormaps_rc ERROR_VARIABLE adl_colormaps_err)
if(NOT adl_colormaps_rc EQUAL 0)
  message(FATAL_ERROR "colour maps: /usr/bin/python3 with matplotlib (Debian python3-matplotlib) "
                      "is needed to generate them: ${adl_colormaps_err}")
endif()
target_include_directories(adl_render PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_include_directories(adl_render PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(adl_render PUBLIC GL_GLEXT_PROTOTYPES)
find_package(Threads REQUIRED)  # PNG sequences compress on worker threads
target_link_libraries(adl_render PUBLIC adl_files PkgConfig::IMGUI PkgConfig::OSMESA PkgConfig::STB
                      Threads::Threads)

# --- window/: the live window of `adlayer view` (SDL2), on app's session and pictures --
# Before app/, so that app/ can link adl_window when it exists; the app libraries it
# links (adl_session, adl_pictures) are defined in app/ (names resolve at generation).
add_subdirectory(window)

# --- app/: the adlayer program, its pictures (adl_pictures) and session (adl_session) --
add_subdirectory(app)

# --- benchmarks (Google Benchmark; results in docs/benchmarks.md) ---------------
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_fd bench/bench_fd.cpp)
  target_link_libraries(bench_fd PRIVATE adl_core benchmark::benchmark)
  # the 2D layer's slab self-gravity (docs/layer2d.md)
  add_executable(bench_sph2d bench/bench_sph2d.cpp)
  target_link_libraries(bench_sph2d PRIVATE adl_sph2d benchmark::benchmark)
  add_executable(bench_slab_gravity bench/bench_slab_gravity.cpp)
  target_link_libraries(bench_slab_gravity PRIVATE adl_sph2d benchmark::benchmark)
  # the 2D layer's maps: the kernel splat and the whole map frame (docs/maps2d.md)
  add_executable(bench_maps2d bench/bench_maps2d.cpp)
  target_link_libraries(bench_maps2d PRIVATE adl_pictures benchmark::benchmark)
endif()

# --- tests ---------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
