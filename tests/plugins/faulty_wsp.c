/* tests/plugins/faulty_wsp.c — WSP plug-ins that misbehave, for the tests of
 * labrador's refusals and guards (tests/cli/wsp_plugin_test.cpp). Built by
 * CMake for the tests only, one library per compile definition:
 *   (none)                     applies, or from t = `at` s does what `fault` says:
 *                              crash, hang, command (returns `command`), status
 *                              (returns 5 with a reason), abort
 *   FAULTY_ABI_VERSION=N       a table of ABI version N
 *   FAULTY_NO_ENTRY            no entry symbol
 *   FAULTY_NO_SAMPLE           a table without sample()
 * Options: "fault=crash at=1.5 command=7"; create refuses "fault=refuse". */
#include <labrador/wsp_controller.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  char fault[16];
  double at;
  int command;
} faulty;

static void* create(const labrador_wsp_channel_info* channel, char* error, size_t error_size) {
  faulty* f = calloc(1, sizeof *f);
  const char* fault = strstr(channel->options, "fault=");
  const char* at = strstr(channel->options, "at=");
  const char* command = strstr(channel->options, "command=");
  if (fault != NULL) sscanf(fault + 6, "%15[a-z]", f->fault);
  f->at = at != NULL ? atof(at + 3) : 0.0;
  f->command = command != NULL ? atoi(command + 8) : 7;
  if (strcmp(f->fault, "refuse") == 0) {
    snprintf(error, error_size, "this test plug-in refuses its options");
    free(f);
    return NULL;
  }
  return f;
}

static void destroy(void* state) { free(state); }

static int sample(void* state, const labrador_wsp_sample* in, labrador_wsp_output* out, char* error,
                  size_t error_size) {
  faulty* f = state;
  out->command = LABRADOR_WSP_APPLY;
  if (in->time < f->at) return 0;
  if (strcmp(f->fault, "crash") == 0) {
    volatile int* nowhere = NULL;
    *nowhere = 1;
  } else if (strcmp(f->fault, "hang") == 0) {
    for (volatile unsigned long i = 0;; ++i) {
    }
  } else if (strcmp(f->fault, "command") == 0) {
    out->command = f->command;
  } else if (strcmp(f->fault, "status") == 0) {
    snprintf(error, error_size, "the test plug-in's sensor failed");
    return 5;
  } else if (strcmp(f->fault, "abort") == 0) {
    abort();
  }
  return 0;
}

#ifdef FAULTY_ABI_VERSION
#define VERSION FAULTY_ABI_VERSION
#else
#define VERSION LABRADOR_WSP_ABI_VERSION
#endif
#ifdef FAULTY_NO_SAMPLE
#define SAMPLE NULL
#else
#define SAMPLE sample
#endif

static const labrador_wsp_controller table = {VERSION, "faulty test plug-in", create, destroy, SAMPLE};

#ifndef FAULTY_NO_ENTRY
LABRADOR_WSP_EXPORT const labrador_wsp_controller* labrador_wsp_controller_entry(void) { return &table; }
#else
LABRADOR_WSP_EXPORT const labrador_wsp_controller* another_entry(void);
LABRADOR_WSP_EXPORT const labrador_wsp_controller* another_entry(void) { return &table; }
#endif
