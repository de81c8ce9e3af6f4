# SPDX-License-Identifier: Apache-2.0
celfx_add_gtest(test_core_hair
  SOURCES
    test_convergence.cpp
    test_interval_cache.cpp
    test_interval_file.cpp
    test_feature_frames.cpp
    test_pipeline.cpp
    test_moving_head.cpp
    test_forcing.cpp
    test_render_scale.cpp
    test_interval_keys.cpp
    test_free_motion.cpp
    test_anchor_track.cpp
    test_oversample.cpp
    test_collider.cpp
  LIBRARIES celfx_hair celfx_skeleton celfx_deform celfx_io)
