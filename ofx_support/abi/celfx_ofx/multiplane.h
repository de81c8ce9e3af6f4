/* SPDX-License-Identifier: Apache-2.0 */
/* The multi-plane extension of OpenFX as Nuke and Natron 2.x implement it:
 * The Foundry's plane suite (FnOfxImageEffectPlaneSuite, version 2) and its
 * properties and action, and Natron's encoding of custom planes as component
 * strings. Written for celfx from the extensions' documentation (The
 * Foundry's fnOfxExtensions.h and Natron's ofxNatron.h descriptions, as
 * published with Natron's copy of the OpenFX headers); only names, values and
 * layouts appear here, and they must match byte for byte.
 *
 * Planes. A plane is one named image of a clip (an OpenEXR layer). The
 * colour plane, kFnOfxImagePlaneColour, is what clipGetImage returns. Any
 * other plane is named by a Natron plane string:
 *
 *   "NatronOfxImageComponentsPlaneName_" <plane id>
 *   [ "_PlaneLabel_" <label> ] [ "_ChannelsLabel_" <channels label> ]
 *   ( "_Channel_" <channel name> ){1..4}
 *
 * e.g. "NatronOfxImageComponentsPlaneName_shadow_Channel_R_Channel_G_Channel_B_Channel_A".
 * The same string is the kOfxImageEffectPropComponents of an image of that
 * plane, whose pixels hold exactly those channels in that order. */
#ifndef CELFX_OFX_MULTIPLANE_H
#define CELFX_OFX_MULTIPLANE_H

#include "celfx_ofx/core.h"
#include "celfx_ofx/image_effect.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The suite. clipGetImagePlane is clipGetImage for one plane (and view);
 * clipGetRegionOfDefinition is per view. Images it returns are released with
 * the image effect suite's clipReleaseImage. */
static const char kFnOfxImageEffectPlaneSuite[] = "uk.co.thefoundry.FnOfxImageEffectPlaneSuite";
typedef struct FnOfxImageEffectPlaneSuiteV2 {
  OfxStatus (*clipGetImagePlane)(OfxImageClipHandle clip, OfxTime time, int view, const char* plane,
                                 const OfxRectD* region, OfxPropertySetHandle* imageHandle);
  OfxStatus (*clipGetRegionOfDefinition)(OfxImageClipHandle clip, OfxTime time, int view, OfxRectD* bounds);
  OfxStatus (*getViewCount)(OfxImageEffectHandle imageEffect, int* nViews);
  OfxStatus (*getViewName)(OfxImageEffectHandle imageEffect, int view, const char** viewName);
} FnOfxImageEffectPlaneSuiteV2;

/* Planes with fixed names. */
static const char kFnOfxImagePlaneColour[] = "uk.co.thefoundry.OfxImagePlaneColour";
static const char kFnOfxImagePlaneForwardMotionVector[] = "uk.co.thefoundry.OfxImagePlaneForwardMotionVector";
static const char kFnOfxImagePlaneBackwardMotionVector[] = "uk.co.thefoundry.OfxImagePlaneBackMotionVector";

/* int x 1, host descriptor (read only) and effect descriptor: the host / the
 * plugin handles planes other than colour. */
static const char kFnOfxImageEffectPropMultiPlanar[] = "uk.co.thefoundry.OfxImageEffectPropMultiPlanar";
/* int x 1, effect descriptor: what the host does with the planes a
 * multi-planar plugin does not produce: 0 block them, 1 pass them through
 * from the clip GetClipComponents names, 2 render each plane separately
 * with clipGetImage (for plugins that are not multi-planar). */
static const char kFnOfxImageEffectPropPassThroughComponents[] =
    "uk.co.thefoundry.OfxImageEffectPropPassThroughComponents";
/* string x N, clip instance (read only): the planes present on the clip. */
static const char kFnOfxImageEffectPropComponentsPresent[] = "uk.co.thefoundry.OfxImageEffectClipPropPlanesPresent";
/* string x N, inArgs of the render action: the planes to render (all of them
 * in this one call); empty means the colour plane. */
static const char kFnOfxImageEffectPropRenderPlanes[] = "OfxImageEffectPropRenderPlanes";
/* int x 1, inArgs of the actions taking a time: the view (0 when absent). */
static const char kFnOfxImageEffectPropView[] = "uk.co.thefoundry.OfxImageEffectPropView";

/* The action asking a multi-planar plugin which planes it produces on Output
 * and needs on each input. inArgs: kOfxPropTime (and the view). outArgs: for
 * each clip a string x N property named
 * kFnOfxImageEffectActionGetClipComponentsPropString + clip name, and the
 * pass-through clip, time and view. */
static const char kFnOfxImageEffectActionGetClipComponents[] =
    "uk.co.thefoundry.OfxImageEffectActionGetClipComponents";
static const char kFnOfxImageEffectActionGetClipComponentsPropString[] = "uk.co.thefoundry.OfxNeededComp_";
static const char kFnOfxImageEffectPropPassThroughClip[] = "uk.co.thefoundry.ImageEffectPropPassThroughClip";
static const char kFnOfxImageEffectPropPassThroughTime[] = "uk.co.thefoundry.ImageEffectPropPassThroughTime";
static const char kFnOfxImageEffectPropPassThroughView[] = "uk.co.thefoundry.ImageEffectPropPassThroughView";

/* Natron's plane strings (see the top of this file). */
static const char kNatronOfxImageComponentsPlaneName[] = "NatronOfxImageComponentsPlaneName_";
static const char kNatronOfxImageComponentsPlaneLabel[] = "_PlaneLabel_";
static const char kNatronOfxImageComponentsPlaneChannelsLabel[] = "_ChannelsLabel_";
static const char kNatronOfxImageComponentsPlaneChannel[] = "_Channel_";

#ifdef __cplusplus
}
#endif

#endif
