# host/sim: the world simulator, in four libraries by dependency (each its own
# folder with include/coopnav/sim/ and src/; all in namespace coopnav::sim):
#   render    coopnav_sim_render    the software renderers (floor, marker, calibration pattern)
#   scenario  coopnav_sim_scenario  scenario files, the cameras they define, the scripted path
#   world     coopnav_sim_world     the world: robot and humanoid plants, board cores, bus, IRTrans
#   missions  coopnav_sim           the runs: coopnav sim, coopnav twin, coopnav slam
# A user of the renderers alone (coopnav calibrate, the vision tests) links no
# firmware, CAN or IR code.
coopnav_add_present_subdirectories(render scenario world missions)
