# SPDX-License-Identifier: Apache-2.0
# NatronRenderer script for golden cases with keyframed parameters: the
# shared natron-render's own graph (Read -> plugin -> Write; its path in
# CELFX_NATRON_GRAPH), then the plugin's keys from CELFX_NATRON_KEYS, JSON
# {param script name: [[frame, [value per dimension]], ...]}, each key
# linear, as celfx's keyed text ("x,y@1;x,y@13") sets them in our host.
# run_golden.py runs it as the graph.py of a folder of links to the shared
# Natron (natron-render reads the graph beside itself), so the shared tool
# is used as it is.
import json
import os

import NatronEngine

exec(open(os.environ["CELFX_NATRON_GRAPH"]).read())  # defines fx (the plugin's node) and fail()

linear = NatronEngine.Natron.KeyframeTypeEnum.eKeyframeTypeLinear
for name, keys in json.loads(os.environ.get("CELFX_NATRON_KEYS", "{}")).items():
    p = fx.getParam(name)
    if p is None:
        fail("no parameter %s on %s" % (name, fx.getPluginID()))
    for frame, values in keys:
        for dim, v in enumerate(values):
            p.setValueAtTime(v, frame, dim)
            p.setInterpolationAtTime(frame, linear, dim)
print("natron-render: keys set on %s" % ", ".join(sorted(json.loads(os.environ.get("CELFX_NATRON_KEYS", "{}")))))
