#store_fixture : writes, verifies and merges synthetic stores for tests / python / test_store_*.py.
#The Python tests take its path from SEASWEEP_STORE_FIXTURE, or else find it in this build
#directory next to SEASWEEP_BINARY(<build> / tests / store_fixture / store_fixture) : CMake 3.25 cannot
#set properties of the tests that tests / CMakeLists.txt creates from here.
add_executable(store_fixture ${CMAKE_CURRENT_SOURCE_DIR} / store_fixture.cpp)
    target_link_libraries(store_fixture PRIVATE seasweep_io seasweep_warnings)
        set_target_properties(store_fixture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} / tests /
                              store_fixture)
