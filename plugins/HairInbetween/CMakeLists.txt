# SPDX-License-Identifier: Apache-2.0
# HairInbetween: simulation-based in-betweens of hand-drawn hair locks
# (thesis 3.2, 5.2). The glue (hair_glue.cpp) turns key drawings into locks,
# skeletons, simulated intervals (core/hair) and ARAP-warped pixels
# (core/deform); the node (hair_inbetween_node.cpp) talks to the host.
celfx_add_plugin(HairInbetween SOURCES schema.cpp hair_glue.cpp hair_inbetween_node.cpp
                 LIBRARIES celfx_hair celfx_deform celfx_skeleton)
