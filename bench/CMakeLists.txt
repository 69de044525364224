# job_bench.sh: the whole job of issue #17 (seasweep convert + seasweep bench --kind job).
# section_bench: 2-D solve throughput, a Wigley I SectionTable, and the panel convergence study
# reported in docs/validation-section.md. Plain std::chrono timing; run from a Release build.
add_executable(section_bench section_bench.cpp)
target_link_libraries(section_bench PRIVATE seasweep_engine seasweep_warnings)
