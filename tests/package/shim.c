/* SPDX-License-Identifier: Apache-2.0 */
/* The isolation test's stand-in for a host's own copy of a library the
   bundles carry: built with that library's SONAME (tests/package/CMakeLists.txt)
   and none of its symbols, loaded into celfx first. A bundle that still asked
   for the original name would be given this file and fail to load. */
int celfx_isolation_shim = 1;
