/* examples/wsp-plugin/slip_deceleration_wsp.c — a WSP controller as a labrador plug-in.
 *
 * A slip + deceleration controller in the manner of the paper's two-state
 * one (§3.6), with a hold phase: the channel's valves dump when a wheel's
 * slide exceeds `release_slide`, or its deceleration beyond the train's
 * exceeds `release_deceleration`, for longer than `release_time`; while
 * dumping they hold once the slide is back under `hold_slide` (the wheel is
 * spinning up: no need to vent more); they re-apply once the slide has been
 * under `reapply_slide` for longer than `reapply_time` and the wheel has
 * stopped accelerating (surface acceleration under `recovery_acceleration`).
 * With release_deceleration = 0 and hold_slide = 0 it is the paper's
 * controller with wsp.reapply_delay = 0.
 *
 * Options (wsp.plugin_options), "key=value" separated by spaces or commas:
 * release_slide, release_time [s], reapply_slide, reapply_time [s],
 * release_deceleration [m/s², 0: off], hold_slide [0: off],
 * recovery_acceleration [m/s²].
 *
 * Build: cmake -S examples/wsp-plugin -B build-plugin && cmake --build build-plugin
 */
#include <labrador/wsp_controller.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  /* options */
  double release_slide, release_time, reapply_slide, reapply_time;
  double release_deceleration, hold_slide, recovery_acceleration;
  /* state */
  double period;
  int releasing;
  double above_release; /* time the release condition has held [s] */
  double below_reapply; /* time the re-apply condition has held [s] */
} controller;

/* Times are summed sample by sample: a millionth of a sample absorbs their
 * round-off, so a threshold of a whole number of samples is passed one sample
 * after it is reached. */
static int longer_than(double held, double limit, double period) { return held > limit + 1e-6 * period; }

static int set_option(controller* c, const char* key, double value) {
  struct { const char* name; double* field; } fields[] = {
      {"release_slide", &c->release_slide},     {"release_time", &c->release_time},
      {"reapply_slide", &c->reapply_slide},     {"reapply_time", &c->reapply_time},
      {"release_deceleration", &c->release_deceleration}, {"hold_slide", &c->hold_slide},
      {"recovery_acceleration", &c->recovery_acceleration},
  };
  for (size_t i = 0; i < sizeof fields / sizeof fields[0]; ++i) {
    if (strcmp(key, fields[i].name) == 0) {
      *fields[i].field = value;
      return 1;
    }
  }
  return 0;
}

/* Reads "key=value key=value"; 0 with a reason in `error` when it cannot. */
static int read_options(controller* c, const char* options, char* error, size_t error_size) {
  char text[1024];
  if (strlen(options) >= sizeof text) {
    snprintf(error, error_size, "options longer than %zu characters", sizeof text - 1);
    return 0;
  }
  strcpy(text, options);
  for (char* item = strtok(text, " ,"); item != NULL; item = strtok(NULL, " ,")) {
    char* equals = strchr(item, '=');
    char* end = NULL;
    if (equals == NULL) {
      snprintf(error, error_size, "option '%s': expected key=value", item);
      return 0;
    }
    *equals = '\0';
    const double value = strtod(equals + 1, &end);
    if (end == equals + 1 || *end != '\0' || !(value >= 0.0 && value < 1e6)) {
      snprintf(error, error_size, "option %s: expected a number >= 0, got '%s'", item, equals + 1);
      return 0;
    }
    if (!set_option(c, item, value)) {
      snprintf(error, error_size,
               "unknown option '%s' (expected release_slide, release_time, reapply_slide, reapply_time, "
               "release_deceleration, hold_slide or recovery_acceleration)",
               item);
      return 0;
    }
  }
  if (!(c->reapply_slide <= c->release_slide) || !(c->hold_slide <= c->release_slide)) {
    snprintf(error, error_size, "expected reapply_slide <= release_slide and hold_slide <= release_slide");
    return 0;
  }
  return 1;
}

static void* create(const labrador_wsp_channel_info* channel, char* error, size_t error_size) {
  controller* c = calloc(1, sizeof *c);
  if (c == NULL) {
    snprintf(error, error_size, "out of memory");
    return NULL;
  }
  c->release_slide = 0.08;
  c->release_time = 0.02;
  c->reapply_slide = 0.04;
  c->reapply_time = 0.02;
  c->release_deceleration = 4.0;
  c->hold_slide = 0.06;
  c->recovery_acceleration = 1e6; /* with a true reference the slide alone shows re-adhesion */
  c->period = channel->sample_period;
  if (!read_options(c, channel->options, error, error_size)) {
    free(c);
    return NULL;
  }
  return c;
}

static void destroy(void* state) { free(state); }

static int sample(void* state, const labrador_wsp_sample* in, labrador_wsp_output* out, char* error,
                  size_t error_size) {
  controller* c = state;
  (void)error;
  (void)error_size;
  /* The channel's largest slide, deceleration beyond the train's and wheel acceleration. */
  double slide = -1.0, excess_deceleration = -1e9, acceleration = -1e9;
  for (uint32_t k = 0; k < in->wheelset_count; ++k) {
    const double s = in->reference_speed > 0.0 ? (in->reference_speed - in->wheel_speed[k]) / in->reference_speed : 0.0;
    if (s > slide) slide = s;
    if (in->reference_acceleration - in->wheel_acceleration[k] > excess_deceleration)
      excess_deceleration = in->reference_acceleration - in->wheel_acceleration[k];
    if (in->wheel_acceleration[k] > acceleration) acceleration = in->wheel_acceleration[k];
  }
  if (!c->releasing) {
    const int sliding =
        slide > c->release_slide || (c->release_deceleration > 0.0 && excess_deceleration > c->release_deceleration);
    c->above_release = sliding ? c->above_release + c->period : 0.0;
    if (longer_than(c->above_release, c->release_time, c->period)) {
      c->releasing = 1;
      c->below_reapply = 0.0;
    }
  } else {
    const int recovered = slide < c->reapply_slide && acceleration < c->recovery_acceleration;
    c->below_reapply = recovered ? c->below_reapply + c->period : 0.0;
    if (longer_than(c->below_reapply, c->reapply_time, c->period)) {
      c->releasing = 0;
      c->above_release = 0.0;
    }
  }
  if (!c->releasing)
    out->command = LABRADOR_WSP_APPLY;
  else
    out->command = c->hold_slide > 0.0 && slide < c->hold_slide ? LABRADOR_WSP_HOLD : LABRADOR_WSP_DUMP;
  return 0;
}

static const labrador_wsp_controller table = {
    LABRADOR_WSP_ABI_VERSION, "slip-deceleration example", create, destroy, sample,
};

LABRADOR_WSP_EXPORT const labrador_wsp_controller* labrador_wsp_controller_entry(void) { return &table; }
