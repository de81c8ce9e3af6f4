/* SPDX-License-Identifier: Apache-2.0 */
/* A broken OFX binary: exports OfxGetNumberOfPlugins but not OfxGetPlugin. */
#define NOGET_EXPORT __attribute__((visibility("default")))

NOGET_EXPORT int OfxGetNumberOfPlugins(void) { return 1; }
