/* SPDX-License-Identifier: Apache-2.0 */
/* OpenFX memory, multi-thread, message, progress and timeline suites (see
 * core.h for provenance). Hosts may lack any of these or offer only a lower
 * version: plugins must fetch them defensively. */
#ifndef CELFX_OFX_SUITES_H
#define CELFX_OFX_SUITES_H

#include "celfx_ofx/core.h"

#ifdef __cplusplus
extern "C" {
#endif

static const char kOfxMemorySuite[] = "OfxMemorySuite";
typedef struct OfxMemorySuiteV1 {
  OfxStatus (*memoryAlloc)(void* handle, size_t nBytes, void** allocatedData);
  OfxStatus (*memoryFree)(void* allocatedData);
} OfxMemorySuiteV1;

static const char kOfxMultiThreadSuite[] = "OfxMultiThreadSuite";
typedef struct OfxMutex* OfxMutexHandle;
typedef void(OfxThreadFunctionV1)(unsigned int threadIndex, unsigned int threadMax, void* customArg);
typedef struct OfxMultiThreadSuiteV1 {
  OfxStatus (*multiThread)(OfxThreadFunctionV1 func, unsigned int nThreads, void* customArg);
  OfxStatus (*multiThreadNumCPUs)(unsigned int* nCPUs);
  OfxStatus (*multiThreadIndex)(unsigned int* threadIndex);
  int (*multiThreadIsSpawnedThread)(void);
  OfxStatus (*mutexCreate)(OfxMutexHandle* mutex, int lockCount);
  OfxStatus (*mutexDestroy)(const OfxMutexHandle mutex);
  OfxStatus (*mutexLock)(const OfxMutexHandle mutex);
  OfxStatus (*mutexUnLock)(const OfxMutexHandle mutex);
  OfxStatus (*mutexTryLock)(const OfxMutexHandle mutex);
} OfxMultiThreadSuiteV1;

static const char kOfxMessageSuite[] = "OfxMessageSuite";
static const char kOfxMessageFatal[] = "OfxMessageFatal";
static const char kOfxMessageError[] = "OfxMessageError";
static const char kOfxMessageWarning[] = "OfxMessageWarning";
static const char kOfxMessageMessage[] = "OfxMessageMessage";
static const char kOfxMessageLog[] = "OfxMessageLog";
static const char kOfxMessageQuestion[] = "OfxMessageQuestion";
typedef struct OfxMessageSuiteV1 {
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId, const char* format, ...);
} OfxMessageSuiteV1;
typedef struct OfxMessageSuiteV2 {
  OfxStatus (*message)(void* handle, const char* messageType, const char* messageId, const char* format, ...);
  OfxStatus (*setPersistentMessage)(void* handle, const char* messageType, const char* messageId,
                                    const char* format, ...);
  OfxStatus (*clearPersistentMessage)(void* handle);
} OfxMessageSuiteV2;

static const char kOfxProgressSuite[] = "OfxProgressSuite";
typedef struct OfxProgressSuiteV1 {
  OfxStatus (*progressStart)(void* effectInstance, const char* label);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress);
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV1;
typedef struct OfxProgressSuiteV2 {
  OfxStatus (*progressStart)(void* effectInstance, const char* message, const char* messageId);
  OfxStatus (*progressUpdate)(void* effectInstance, double progress);
  OfxStatus (*progressEnd)(void* effectInstance);
} OfxProgressSuiteV2;

static const char kOfxTimeLineSuite[] = "OfxTimeLineSuite";
typedef struct OfxTimeLineSuiteV1 {
  OfxStatus (*getTime)(void* instance, double* time);
  OfxStatus (*gotoTime)(void* instance, double time);
  OfxStatus (*getTimeBounds)(void* instance, double* firstTime, double* lastTime);
} OfxTimeLineSuiteV1;

#ifdef __cplusplus
}
#endif
#endif /* CELFX_OFX_SUITES_H */
