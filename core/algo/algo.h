// SPDX-License-Identifier: Apache-2.0
#pragma once
// celfx core image operations.
//
// Every function here follows the same rules (as OpenImageIO's ImageBufAlgo
// does); each function documents only its exceptions:
//  - The destination comes first, the sources after it.
//  - `roi` is the region of the destination to write, in pixels of the
//    canonical frame (core/image/roi.h). An empty roi means "all of dst".
//    Pixels of dst outside roi are left untouched.
//  - Source pixels outside a source's bounds read as 0 (transparent black),
//    which is right for premultiplied images.
//  - `nthreads` is the number of threads to use; 0 means the hardware's.
//    Results are bitwise identical for every thread count: work is split by
//    rows or columns, never by reductions whose order depends on the split.
//  - The result is a Status; on failure dst may be partly written, and the
//    message says which argument was wrong.
//  - Sources and destination must have equal channel counts unless stated.
//    A destination may not alias a source unless stated.

#include "core/algo/blur.h"
#include "core/algo/over.h"
#include "core/algo/parallel.h"
