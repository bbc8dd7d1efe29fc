find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per source file tests/<dir>/test_*.cpp, linked to that
# directory's library: solver -> adl_core, sph -> adl_sph, grid -> adl_grid,
# render -> adl_render, app -> everything (those tests run the adlayer binary).
function(adl_add_tests dir libs)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      ADL_BINARY="${CMAKE_BINARY_DIR}/adlayer" ADL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    # Tests that run the adlayer binary (tests/run_binary.hpp) build it first; the others
    # build without it (a subset such as the sanitizer check of .ci/run builds only its own).
    file(READ ${src} content)
    if(content MATCHES "run_binary\\.hpp\"")
      add_dependencies(${name} adlayer)
    endif()
    # label: folder/executable (ctest -L '^solver/' or -L '/test_sph_kernel$')
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${dir}/${name}")
  endforeach()
endfunction()

adl_add_tests(solver adl_core)
adl_add_tests(sph "adl_sph;adl_grid")  # the layer tests compare with the grid reference
adl_add_tests(grid adl_grid)
adl_add_tests(sph2d "adl_sph2d;adl_sph;adl_linear")  # the 2D layer against 1D and the linear theory
adl_add_tests(linear adl_linear)
adl_add_tests(render "adl_core;adl_render")
target_link_libraries(test_render_frames PRIVATE adl_pictures)  # app/pictures/
target_link_libraries(test_render_escape PRIVATE adl_pictures)  # app/pictures/ (the ion tracker)
adl_add_tests(app adl_solver)
target_link_libraries(test_clock PRIVATE adl_session)  # Run, its pictures and the Lua API in-process
if(TARGET adl_window)
  target_link_libraries(test_view_history PRIVATE adl_window)  # window/frame_history.cpp
endif()
# Eigen's dense LU is the reference of the banded implicit-drift Jacobian's solve.
target_link_libraries(test_sph_implicit PRIVATE Eigen3::Eigen)

# libFuzzer smoke run of the console/scene input (needs clang++; skipped without it).
find_program(ADL_CLANGXX NAMES clang++ clang++-14)
find_program(ADL_CLANG NAMES clang clang-14)
if(ADL_CLANGXX AND ADL_CLANG)
  include(ExternalProject)
  ExternalProject_Add(adl_fuzz
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${ADL_CLANGXX} -DCMAKE_C_COMPILER=${ADL_CLANG}
               -DCMAKE_BUILD_TYPE=RelWithDebInfo
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
  add_test(NAME FuzzConsole.Smoke
    COMMAND ${CMAKE_BINARY_DIR}/fuzz/fuzz_console -runs=3000 -max_total_time=60 -timeout=10
            -rss_limit_mb=4096 ${CMAKE_BINARY_DIR}/fuzz_corpus ${CMAKE_SOURCE_DIR}/fuzz/corpus)
  set_tests_properties(FuzzConsole.Smoke PROPERTIES TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz_corpus)
  # the snapshot reader and restore on mutated snapshots (seeds: small fd, grid, sph files);
  # the seed snapshots only (no mutation): HDF5 itself crashes on some corrupt files
  # (docs/testing.md), and which mutations a run reaches changes with every build, so a
  # mutating smoke test would be flaky; the campaign is run by hand (docs/testing.md)
  add_test(NAME FuzzSnapshot.Smoke
    COMMAND ${CMAKE_BINARY_DIR}/fuzz/fuzz_snapshot -runs=0 -timeout=20 -rss_limit_mb=4096
            ${CMAKE_SOURCE_DIR}/fuzz/corpus_snapshot)
  set_tests_properties(FuzzSnapshot.Smoke PROPERTIES TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1")
  # the command line and the parameter parser (fuzz/fuzz_cli.cpp): the seeds of
  # fuzz/corpus_cli (every command, bad numbers, times, sizes, lists); the campaign by hand
  add_test(NAME FuzzCli.Smoke
    COMMAND ${CMAKE_BINARY_DIR}/fuzz/fuzz_cli -runs=0 -timeout=10 -rss_limit_mb=4096
            ${CMAKE_SOURCE_DIR}/fuzz/corpus_cli)
  set_tests_properties(FuzzCli.Smoke PROPERTIES TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=print_stacktrace=1")
else()
  message(STATUS "clang++ not found: the libFuzzer smoke test of the console is left out")
endif()

# python/adlayer.py on the binary's files (tests/python; docs/python.md). The system python
# (Debian's python3-h5py lives there, not in a pyenv or venv one); exit 77 = skipped, with
# the message "SKIPPED: h5py is missing", where numpy or h5py cannot be imported.
find_program(ADL_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(ADL_SYSTEM_PYTHON3 python3)
if(ADL_SYSTEM_PYTHON3)
  add_test(NAME PythonReader.LoadsEveryFileAgainstTheCsv
    COMMAND ${ADL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_adlayer.py
            ${CMAKE_BINARY_DIR}/adlayer ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/python_reader_test)
  set_tests_properties(PythonReader.LoadsEveryFileAgainstTheCsv PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "python/test_adlayer")
  # the XDMF sidecars: xmllint against tests/xdmf/Xdmf.dtd, read back with h5py (skipped
  # without xmllint, Debian libxml2-utils)
  add_test(NAME XdmfSidecars.ValidAndReadBackAgainstTheHdf5
    COMMAND ${ADL_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_xdmf.py
            ${CMAKE_BINARY_DIR}/adlayer ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/xdmf_test)
  set_tests_properties(XdmfSidecars.ValidAndReadBackAgainstTheHdf5 PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "python/test_xdmf")
else()
  message(STATUS "python3 not found: the tests of python/adlayer.py and the XDMF sidecars are left out")
endif()
# splash's PNGs are read with stb_image (tests/app/test_files_splash.cpp)
target_link_libraries(test_files_splash PRIVATE PkgConfig::STB)
target_link_libraries(test_maps2d_outputs PRIVATE PkgConfig::STB)
