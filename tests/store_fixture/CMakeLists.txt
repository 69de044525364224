# store_fixture: writes, verifies and merges synthetic stores for tests/python/test_store_*.py,
# which find it through SEASWEEP_STORE_FIXTURE (set in tests/CMakeLists.txt).
add_executable(store_fixture ${CMAKE_CURRENT_SOURCE_DIR}/store_fixture.cpp)
target_link_libraries(store_fixture PRIVATE seasweep_io seasweep_warnings)
