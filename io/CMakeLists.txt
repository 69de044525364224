# Card decks, TOML, the HDF5 store, reports and exports. Depends on engine only.
file(GLOB_RECURSE SEASWEEP_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seasweep_io STATIC ${SEASWEEP_IO_SOURCES})
target_include_directories(seasweep_io PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(seasweep_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(seasweep_io
  PUBLIC seasweep_engine seasweep_sweep ${HDF5_C_LIBRARIES} ${HDF5_HL_LIBRARIES} tomlplusplus::tomlplusplus
  PRIVATE seasweep_warnings)
