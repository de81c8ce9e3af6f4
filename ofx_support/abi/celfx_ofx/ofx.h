/* SPDX-License-Identifier: Apache-2.0 */
/* Everything of the OpenFX C ABI that celfx uses. */
#ifndef CELFX_OFX_H
#define CELFX_OFX_H
#include "celfx_ofx/core.h"
#include "celfx_ofx/property.h"
#include "celfx_ofx/param.h"
#include "celfx_ofx/image_effect.h"
#include "celfx_ofx/suites.h"
#include "celfx_ofx/multiplane.h"
#endif
