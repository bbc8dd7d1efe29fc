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
    if(dir STREQUAL "app")
      add_dependencies(${name} adlayer)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

adl_add_tests(solver adl_core)
adl_add_tests(sph adl_sph)
adl_add_tests(grid adl_grid)
if(TARGET adl_render)
  adl_add_tests(render "adl_core;adl_render")
endif()
adl_add_tests(app adl_solver)
