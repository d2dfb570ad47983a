# bench_world: lock-step world simulator real-time factor and
# camera render times.
coopnav_add_benchmark(NAME bench_world SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_world.cpp LIBS coopnav_sim_world)
