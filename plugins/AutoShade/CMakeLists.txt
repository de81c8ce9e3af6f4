# SPDX-License-Identifier: Apache-2.0
celfx_add_plugin(AutoShade SOURCES schema.cpp geometry.cpp autoshade_node.cpp LIBRARIES celfx_toon)
