# SPDX-License-Identifier: Apache-2.0
# HairInbetween's node-level tests beside its golden cases (cases/): the glue
# on drawn keys (no host), and the bundle driven through our host (bad
# input, any order / tiles / threads, render scale, keyFrames) and celfx.
celfx_add_gtest(test_hair_inbetween_node
  SOURCES test_hair_glue.cpp test_hair_inbetween_node.cpp test_svg_keys.cpp test_simulation_cache.cpp
          test_clone_motion.cpp
  LIBRARIES celfx_ofx_host celfx_hair_inbetween celfx_io)
add_dependencies(test_hair_inbetween_node celfx_plugin_HairInbetween celfx)
