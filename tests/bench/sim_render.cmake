# bench_sim_render: the world simulator's camera frames, fast
# path vs the reference ray caster in the same process.
coopnav_add_benchmark(NAME bench_sim_render SOURCES ${CMAKE_CURRENT_LIST_DIR}/bench_sim_render.cpp LIBS coopnav_sim_world)
