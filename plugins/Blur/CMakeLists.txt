# SPDX-License-Identifier: Apache-2.0
celfx_add_plugin(Blur SOURCES blur_node.cpp LIBRARIES celfx_algo)
