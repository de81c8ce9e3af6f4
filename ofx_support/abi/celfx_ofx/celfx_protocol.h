/* SPDX-License-Identifier: Apache-2.0 */
/* celfx's own protocol between its plugins and the hosts that know it (the
 * celfx runner, its tests): names of parameters the plugin-side adapter
 * adds to every node or that nodes declare for the runner to find. Any
 * other OFX host sees them as ordinary (or secret) parameters and needs
 * nothing of them. Not part of OpenFX; kept beside our OFX declarations so
 * that the adapter (ofx_support/plugin), the runner (ofx_support/runner)
 * and the node glue (plugins/) share one spelling, and core/ needs none. */
#ifndef CELFX_OFX_CELFX_PROTOCOL_H
#define CELFX_OFX_CELFX_PROTOCOL_H

/* The choice parameter the adapter adds to every node: which output layer
 * the OFX Output clip carries. */
#define kCelfxParamOutputLayer "outputLayer"

/* The hidden string parameter the adapter adds beside it, listing every
 * output layer and its channels ("shadow:R,G,B,A;N:X,Y,Z"), so that a host
 * that wants all layers (celfx) can render each in turn. */
#define kCelfxParamOutputLayers "celfxOutputLayers"

/* The boolean parameter of a node that has a GPU path; `celfx --gpu` turns
 * it on for every node that declares it. */
#define kCelfxParamUseGPU "useGPU"

/* The secret string parameter of a node with work shared by many frames (a
 * simulation cache): its default says what that work is. Such a node notes
 * the frames Begin Sequence Render gives and does the work over all of
 * them in the sequence's first render (OFX lets it fetch its inputs only
 * there; Natron recurses otherwise), keeping it where its frames find it
 * (a cache file). `celfx job` then gives the farm job a SharedWork step,
 * run once, that the Render step depends on (celfx --shared-work-only runs
 * it: Begin Sequence Render, a render of the first frame, dropped, End
 * Sequence Render). */
#define kCelfxParamSharedWork "celfxSharedWork"

/* Optional beside it: a secret string parameter whose default names the
 * (string) parameter that switches the shared work on; the node then has
 * shared work only where that parameter is not empty (HairInbetween:
 * "simulationCache"), so a job without a cache gets no SharedWork step. */
#define kCelfxParamSharedWorkSwitch "celfxSharedWorkSwitch"

#endif /* CELFX_OFX_CELFX_PROTOCOL_H */
