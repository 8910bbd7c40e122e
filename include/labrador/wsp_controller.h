/* labrador/wsp_controller.h — the C ABI of a plug-in WSP controller (docs/wsp.md "Plug-in controllers").
 *
 * A plug-in is a shared library that exports one symbol,
 *
 *     const labrador_wsp_controller* labrador_wsp_controller_entry(void);
 *
 * returning a table that lives as long as the library. labrador reads its
 * `abi_version` first and refuses a library whose version is not
 * LABRADOR_WSP_ABI_VERSION, or whose table lacks a function, before any run.
 *
 * For each WSP channel of a run (one per wheelset, or per bogie), labrador
 * calls `create` once with the channel's description and the scenario's
 * `wsp.plugin_options`; the pointer it returns is the plug-in's own state,
 * passed to every `sample` of that channel and to `destroy` at the end of the
 * run. At each controller sample (`wsp.sample_period`) `sample` receives the
 * channel's measurements and writes the command of its valve pair. Channels
 * of one run are called from one thread, never two at once; different runs
 * may run on different threads at the same time, so a plug-in keeps its state
 * in what `create` returns, not in globals.
 *
 * Units are SI: m/s, m/s², s. The structs are only ever extended at their end;
 * a change that moves a field raises the version.
 */
#ifndef LABRADOR_WSP_CONTROLLER_H
#define LABRADOR_WSP_CONTROLLER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define LABRADOR_WSP_ABI_VERSION 1u
/* The most wheelsets a channel has (a bogie channel has 2). */
#define LABRADOR_WSP_MAX_WHEELSETS 4u
/* The name of the entry symbol, for dlsym. */
#define LABRADOR_WSP_ENTRY_SYMBOL "labrador_wsp_controller_entry"

/* The command of a channel's valve pair (hold valve, dump valve):
 * APPLY lets the brake's demand through, HOLD keeps the brake cylinder's
 * pressure (both valves closed), DUMP vents it. */
enum labrador_wsp_valve { LABRADOR_WSP_APPLY = 0, LABRADOR_WSP_HOLD = 1, LABRADOR_WSP_DUMP = 2 };

/* A channel as `create` sees it. */
typedef struct labrador_wsp_channel_info {
  uint32_t channel;        /* 0-based, over the train */
  uint32_t vehicle;        /* 0-based */
  uint32_t wheelset_count; /* of this channel, 1..LABRADOR_WSP_MAX_WHEELSETS */
  double sample_period;    /* between calls of `sample` [s] */
  const char* options;     /* wsp.plugin_options of the scenario ("" when none); valid only during `create` */
} labrador_wsp_channel_info;

/* One controller sample of a channel. */
typedef struct labrador_wsp_sample {
  double time;                   /* t [s] */
  double reference_speed;        /* the WSP's train speed: true or estimated (wsp.reference) [m/s] */
  double reference_acceleration; /* its change over the last sample period [m/s²] */
  double brake_demand;           /* the driver's demand as a deceleration [m/s²] */
  uint32_t wheelset_count;       /* entries used below */
  /* Per wheelset of the channel: its speed ωR as the WSP measures it (with
   * the diameter error, wsp.diameter_errors) [m/s], the change of that over
   * the last sample period [m/s²], and the friction brake force demanded of it
   * at the rail before the WSP acts [N]. */
  double wheel_speed[LABRADOR_WSP_MAX_WHEELSETS];
  double wheel_acceleration[LABRADOR_WSP_MAX_WHEELSETS];
  double friction_demand[LABRADOR_WSP_MAX_WHEELSETS];
} labrador_wsp_sample;

/* What `sample` writes. */
typedef struct labrador_wsp_output {
  int32_t command; /* an enum labrador_wsp_valve value; labrador sets APPLY before the call */
} labrador_wsp_output;

typedef struct labrador_wsp_controller {
  uint32_t abi_version; /* LABRADOR_WSP_ABI_VERSION */
  const char* name;     /* shown in messages, e.g. "acme-wsp 2.1" */
  /* The channel's state, or NULL with a reason (NUL-terminated, at most
   * error_size bytes) written into `error`: the run is then refused. */
  void* (*create)(const labrador_wsp_channel_info* channel, char* error, size_t error_size);
  void (*destroy)(void* state);
  /* 0 on success; anything else ends the run, with the reason written into
   * `error` as for `create`. */
  int (*sample)(void* state, const labrador_wsp_sample* in, labrador_wsp_output* out, char* error,
                size_t error_size);
} labrador_wsp_controller;

typedef const labrador_wsp_controller* (*labrador_wsp_controller_entry_fn)(void);

#if defined(__GNUC__)
#define LABRADOR_WSP_EXPORT __attribute__((visibility("default")))
#else
#define LABRADOR_WSP_EXPORT
#endif

/* The entry symbol a plug-in defines (and exports, built with hidden visibility). */
LABRADOR_WSP_EXPORT const labrador_wsp_controller* labrador_wsp_controller_entry(void);

#ifdef __cplusplus
}
#endif

#endif /* LABRADOR_WSP_CONTROLLER_H */
