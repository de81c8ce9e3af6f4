# SPDX-License-Identifier: Apache-2.0
# core/hair: HairInbetween's simulation mode (thesis §3.2.33-34): the
# convergence torque, the interval simulation and its cache, feature frames;
# the keys' locks, their roots, and one interval end to end (interval_plan:
# locks -> skeletons -> simulation -> ARAP-warped pixels); one key's locks
# moved with no key after them (key_plan: Clone motion's and the free
# motion, free_motion.h) and the head's path from a tracker (anchor_track).
add_library(celfx_hair STATIC
  locks.cpp
  lock_roots.cpp
  param_text.cpp
  interval_plan.cpp
  key_plan.cpp
  anchor_track.cpp
  free_motion.cpp
  matte_collider.cpp
  convergence.cpp
  interval.cpp
  interval_cache.cpp
  interval_file.cpp
  feature_frames.cpp
)
celfx_warnings(celfx_hair)
celfx_module_headers(celfx_hair core/hair)
target_link_libraries(celfx_hair PUBLIC celfx_linkage celfx_skeleton celfx_deform celfx_files celfx_algo Threads::Threads)
