# SPDX-License-Identifier: Apache-2.0
# core/hair: HairInbetween's simulation mode (thesis §3.2.33-34): the
# convergence torque, the interval simulation and its cache, feature frames.
add_library(celfx_hair STATIC
  convergence.cpp
  interval.cpp
  interval_cache.cpp
  interval_file.cpp
  feature_frames.cpp
)
celfx_warnings(celfx_hair)
target_link_libraries(celfx_hair PUBLIC celfx_linkage celfx_io Threads::Threads)
