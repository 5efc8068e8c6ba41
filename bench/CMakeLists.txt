# Benchmarks (run by bench/run.sh, not by the tests: they print figures, they assert nothing).
add_executable(gen_scenes gen_scenes.cpp)
add_executable(ceiling ceiling.cpp)
add_executable(measure measure.cpp)
add_executable(envmap_bench envmap_bench.cpp)
target_link_libraries(envmap_bench PRIVATE scenec_passes)
