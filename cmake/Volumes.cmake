# Volumes made from models/ by hfvox, for the demo, the scenes' tests and the benchmarks.
# hfnpr_volume(NAME MODEL [hfvox voxelize options...]) writes volumes/NAME.df3 and NAME.inc in
# the build tree; target volume_NAME builds them (part of ALL).
set(HFNPR_VOLUMES_DIR ${CMAKE_BINARY_DIR}/volumes)
file(MAKE_DIRECTORY ${HFNPR_VOLUMES_DIR})

function(hfnpr_volume name model)
  set(df3 ${HFNPR_VOLUMES_DIR}/${name}.df3)
  set(inc ${HFNPR_VOLUMES_DIR}/${name}.inc)
  add_custom_command(OUTPUT ${df3} ${inc}
    COMMAND $<TARGET_FILE:hfvox> voxelize ${CMAKE_SOURCE_DIR}/models/${model} -o ${df3} --quiet ${ARGN}
    DEPENDS hfvox ${CMAKE_SOURCE_DIR}/models/${model}
    COMMENT "hfvox voxelize models/${model} -> volumes/${name}.df3"
    VERBATIM)
  add_custom_target(volume_${name} ALL DEPENDS ${df3} ${inc})
endfunction()

# The thesis's volumes: 200^3 over -8..8 (section 5.1), as float DF3 (voxel-centred). The
# steam's density s[1] peaks at about 0.24 and the thin smoke's at 0.30: --range maps that peak
# to 1, so the scenes' thresholds read as fractions of the densest steam.
hfnpr_volume(steam steam.hf --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25)
hfnpr_volume(thinsmoke thinsmoke.hf --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.3)
hfnpr_volume(cylinder_smooth cylinder.hf --res 128 --bbox -8,-8,-8,8,8,8 --format df3-float --param 0)
hfnpr_volume(cylinder_turbulent cylinder.hf --res 128 --bbox -8,-8,-8,8,8,8 --format df3-float --param 1)
# The same steam as a stock 8-bit DF3 for the realistic (stock media) rendering.
hfnpr_volume(steam8 steam.hf --res 200 --bbox -8,-8,-8,8,8,8 --format df3-8 --range 0,0.25)
