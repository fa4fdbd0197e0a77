// SPDX-License-Identifier: MIT
// An external diagnoser in C with Eclipse Cyclone DDS (Debian's 0.10.2), written from
// docs/PROTOCOL.md alone: the types are generated from idl/ by Cyclone's idlc at build time.
// It runs the same scheme as examples/external_diagnoser (a low-pass p/q/r threshold) with the
// same options, so on the same values it gives the same fingerprint.
//
// Usage: fdisim_example_cyclone_diagnoser --domain D [--token T] [--name ext] --last-step K
//        [--rate-divider 4] [--sensors-divider 1] [--base-rate-hz 200] [--interface 127.0.0.1]
//        [--peer ADDRESS]... [--threshold-deg-s 2] [--time-constant-s 1] [--confirm-steps 10]
//        [--join-timeout 30]
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <dds/dds.h>

#include "fdisim_diagnosis.h"
#include "fdisim_msgs.h"
#include "fdisim_run_control.h"

#define MAX_PEERS 8
#define STORE 2048  // > grant window (at most 512) + one report batch (32): PROTOCOL.md section 3
#define BATCH 32

typedef struct {
  int domain;
  unsigned long long token;
  bool token_given;
  const char* name;
  long long last_step;
  int divider;
  int sensors_divider;
  double base_rate_hz;
  const char* interface_address;
  const char* peers[MAX_PEERS];
  int peer_count;
  double threshold_radps;
  double time_constant_s;
  int confirm_steps;
  double join_timeout_s;
} Options;

static void usage_error(const char* what) {
  fprintf(stderr, "cyclone_diagnoser: %s (see the usage at the top of cyclone_diagnoser.c)\n",
          what);
  exit(2);
}

static double number(const char* option, const char* text) {
  char* end = NULL;
  errno = 0;
  const double x = strtod(text, &end);
  if (errno != 0 || end == text || *end != '\0') {
    fprintf(stderr, "cyclone_diagnoser: %s: '%s' is not a number\n", option, text);
    exit(2);
  }
  return x;
}

static Options parse(int argc, char** argv) {
  Options o = {.domain = -1,
               .name = "ext",
               .last_step = -1,
               .divider = 4,
               .sensors_divider = 1,
               .base_rate_hz = 200,
               .interface_address = "127.0.0.1",
               .threshold_radps = 2.0 * M_PI / 180.0,
               .time_constant_s = 1.0,
               .confirm_steps = 10,
               .join_timeout_s = 30};
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (strcmp(a, "--help") == 0) {
      printf("fdisim_example_cyclone_diagnoser --domain D [--token T] [--name ext] --last-step K\n"
             "  [--rate-divider 4] [--sensors-divider 1] [--base-rate-hz 200]\n"
             "  [--interface 127.0.0.1] [--peer ADDRESS]... [--threshold-deg-s 2]\n"
             "  [--time-constant-s 1] [--confirm-steps 10] [--join-timeout 30]\n"
             "An external diagnoser (docs/PROTOCOL.md) with Cyclone DDS.\n");
      exit(0);
    }
    if (i + 1 >= argc) usage_error("an option needs a value");
    const char* v = argv[++i];
    if (strcmp(a, "--domain") == 0)
      o.domain = (int)number(a, v);
    else if (strcmp(a, "--token") == 0)
      o.token = strtoull(v, NULL, 10), o.token_given = true;
    else if (strcmp(a, "--name") == 0)
      o.name = v;
    else if (strcmp(a, "--last-step") == 0)
      o.last_step = (long long)number(a, v);
    else if (strcmp(a, "--rate-divider") == 0)
      o.divider = (int)number(a, v);
    else if (strcmp(a, "--sensors-divider") == 0)
      o.sensors_divider = (int)number(a, v);
    else if (strcmp(a, "--base-rate-hz") == 0)
      o.base_rate_hz = number(a, v);
    else if (strcmp(a, "--interface") == 0)
      o.interface_address = v;
    else if (strcmp(a, "--peer") == 0) {
      if (o.peer_count == MAX_PEERS) usage_error("too many --peer");
      o.peers[o.peer_count++] = v;
    } else if (strcmp(a, "--threshold-deg-s") == 0)
      o.threshold_radps = number(a, v) * M_PI / 180.0;
    else if (strcmp(a, "--time-constant-s") == 0)
      o.time_constant_s = number(a, v);
    else if (strcmp(a, "--confirm-steps") == 0)
      o.confirm_steps = (int)number(a, v);
    else if (strcmp(a, "--join-timeout") == 0)
      o.join_timeout_s = number(a, v);
    else {
      fprintf(stderr, "cyclone_diagnoser: unknown option %s\n", a);
      exit(2);
    }
  }
  if (o.domain < 0 || o.domain > 232 || o.last_step < 0 || o.divider < 1 ||
      o.sensors_divider < 1 || strlen(o.name) > 64) {
    usage_error("--domain 0..232 and --last-step are required; dividers >= 1; a name <= 64");
  }
  if (!o.token_given) o.token = (unsigned long long)o.domain;  // as fdisim launch --domain
  return o;
}

// ---- fdisim-digest-v1 (PROTOCOL.md section 5) ----------------------------------------------

typedef struct {
  uint64_t h;
} Digest;

static Digest digest_start(void) { return (Digest){0xCBF29CE484222325ull}; }

static void digest_add(Digest* d, uint64_t w) {
  d->h ^= w;
  d->h *= 0x9E3779B97F4A7C15ull;
  d->h ^= d->h >> 29;
}

static uint64_t le64(const unsigned char* b) {
  uint64_t w = 0;
  for (int i = 7; i >= 0; --i) w = (w << 8) | b[i];
  return w;
}

static void digest_bytes(Digest* d, const unsigned char* b, size_t n) {
  size_t i = 0;
  for (; i + 8 <= n; i += 8) digest_add(d, le64(b + i));
  unsigned char tail[8] = {0};
  memcpy(tail, b + i, n - i);
  digest_add(d, le64(tail));
  digest_add(d, (uint64_t)n);
}

static void put_le(unsigned char* b, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) b[i] = (unsigned char)(value >> (8 * i));
}

/// The XCDR1 body of a Diagnosis, byte for byte as PROTOCOL.md section 5 lays it out (408 bytes).
static uint64_t diagnosis_digest(const fdisim_msg_Diagnosis* s) {
  unsigned char b[408] = {0};  // padding zero
  put_le(b + 0, s->header.run_id, 8);
  put_le(b + 8, s->header.step, 8);
  b[16] = s->fault_detected ? 1 : 0;
  put_le(b + 18, (uint16_t)s->isolated_target, 2);
  put_le(b + 20, (uint16_t)s->under_test, 2);
  put_le(b + 22, s->signal_count, 2);
  for (int i = 0; i < 48; ++i) {
    uint64_t bits;
    memcpy(&bits, &s->signals[i], 8);
    put_le(b + 24 + 8 * i, bits, 8);
  }
  Digest d = digest_start();
  digest_bytes(&d, b, sizeof b);
  return d.h;
}

// ---- the scheme: p/q/r low-pass threshold (as examples/external_diagnoser) ------------------

typedef struct {
  double alpha, threshold;
  int confirm;
  double filtered[3];
  int count[3];
} Scheme;

static void scheme_step(Scheme* m, const fdisim_msg_SensorReadings* r, fdisim_msg_Diagnosis* out) {
  out->fault_detected = false;
  out->isolated_target = -1;
  out->under_test = -1;
  out->signal_count = 4;
  for (int axis = 0; axis < 3; ++axis) {
    m->filtered[axis] += m->alpha * (r->gyro_B_radps[axis] - m->filtered[axis]);
    m->count[axis] = fabs(m->filtered[axis]) > m->threshold ? m->count[axis] + 1 : 0;
    out->signals[axis] = m->filtered[axis];
    if (m->count[axis] >= m->confirm) {
      out->fault_detected = true;
      if (out->isolated_target < 0) out->isolated_target = (int16_t)axis;
    }
  }
  out->signals[3] = m->threshold;
}

// ---- DDS ------------------------------------------------------------------------------------

typedef struct {
  Options o;
  dds_entity_t participant, report_writer, grant_reader, readings_reader, diagnosis_writer;
  dds_entity_t waitset;
  bool announced;
  uint64_t run_id;
  long long granted;
  uint8_t state;
  char reason[257];
  fdisim_msg_SensorReadings store[STORE];  // by header.step % STORE
  bool stored[STORE];
  long long stored_step[STORE];
  fdisim_ctl_Report report;
  fdisim_ctl_StepEntry batch[BATCH];
  long long completed;
} Member;

static void check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    fprintf(stderr, "cyclone_diagnoser: %s: %s\n", what, dds_strretcode(rc));
    exit(1);
  }
}

static double now_s(void) { return (double)dds_time() / 1e9; }

/// Cyclone's configuration: one interface; SPDP by multicast there (on 127.0.0.1 too, where
/// Fast DDS also uses it) and by unicast to every --peer.
static void create_domain(const Options* o) {
  char xml[2048];
  int n = snprintf(xml, sizeof xml,
                   "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
                   "<NetworkInterface address=\"%s\" multicast=\"true\"/></Interfaces>"
                   "<AllowMulticast>spdp</AllowMulticast></General>"
                   "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
                   "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers>",
                   o->interface_address);
  for (int i = 0; i < o->peer_count; ++i) {
    n += snprintf(xml + n, sizeof xml - (size_t)n, "<Peer address=\"%s\"/>", o->peers[i]);
  }
  snprintf(xml + n, sizeof xml - (size_t)n, "</Peers></Discovery></Domain></CycloneDDS>");
  const dds_entity_t domain = dds_create_domain((dds_domainid_t)o->domain, xml);
  check(domain, "dds_create_domain");
}

/// PROTOCOL.md section 3, data topics: RELIABLE, KEEP_ALL with 1024 samples, VOLATILE; XCDR1.
static dds_qos_t* data_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(q, 1024, 1, 1024);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

static dds_entity_t topic(Member* m, const dds_topic_descriptor_t* type, const char* name) {
  const dds_entity_t t = dds_create_topic(m->participant, type, name, NULL, NULL);
  if (t < 0) {
    fprintf(stderr, "cyclone_diagnoser: cannot create topic %s: %s\n", name, dds_strretcode(t));
    exit(1);
  }
  return t;
}

/// PROTOCOL.md section 4.1: where our pid means something.
static void host_id(char* out, size_t size) {
  out[0] = '\0';
  FILE* f = fopen("/proc/sys/kernel/random/boot_id", "r");
  char boot[64] = {0};
  struct stat ns;
  if (f == NULL) return;
  const bool ok = fgets(boot, sizeof boot, f) != NULL && stat("/proc/self/ns/pid", &ns) == 0;
  fclose(f);
  if (!ok) return;
  boot[strcspn(boot, "\n")] = '\0';
  snprintf(out, size, "%s/%llu", boot, (unsigned long long)ns.st_ino);
}

static void open_member(Member* m) {
  const Options* o = &m->o;
  create_domain(o);
  m->participant = dds_create_participant((dds_domainid_t)o->domain, NULL, NULL);
  check(m->participant, "dds_create_participant");
  char partition[64];
  snprintf(partition, sizeof partition, "fdisim-%llu", o->token);
  dds_qos_t* pq = dds_create_qos();
  dds_qset_partition1(pq, partition);
  const dds_entity_t pub = dds_create_publisher(m->participant, pq, NULL);
  const dds_entity_t sub = dds_create_subscriber(m->participant, pq, NULL);
  dds_delete_qos(pq);
  check(pub, "dds_create_publisher");
  check(sub, "dds_create_subscriber");

  char diagnosis_topic[128];
  snprintf(diagnosis_topic, sizeof diagnosis_topic, "rt/fdisim/diagnosis/%s", o->name);
  const dds_entity_t report = topic(m, &fdisim_ctl_Report_desc, "rt/fdisim/report");
  const dds_entity_t grant = topic(m, &fdisim_ctl_Grant_desc, "rt/fdisim/grant");
  const dds_entity_t readings =
      topic(m, &fdisim_msg_SensorReadings_desc, "rt/fdisim/sensor_readings");
  const dds_entity_t diagnosis = topic(m, &fdisim_msg_Diagnosis_desc, diagnosis_topic);

  dds_qos_t* rq = data_qos();  // reports: AUTOMATIC liveliness, lease 0.8 s
  dds_qset_liveliness(rq, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(800));
  m->report_writer = dds_create_writer(pub, report, rq, NULL);
  dds_delete_qos(rq);
  dds_qos_t* gq = dds_create_qos();  // grants: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1
  dds_qset_reliability(gq, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(gq, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(gq, DDS_HISTORY_KEEP_LAST, 1);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(gq, 1, &xcdr1);
  m->grant_reader = dds_create_reader(sub, grant, gq, NULL);
  dds_delete_qos(gq);
  dds_qos_t* dq = data_qos();
  m->readings_reader = dds_create_reader(sub, readings, dq, NULL);
  m->diagnosis_writer = dds_create_writer(pub, diagnosis, dq, NULL);
  dds_delete_qos(dq);
  check(m->report_writer, "report writer");
  check(m->grant_reader, "grant reader");
  check(m->readings_reader, "sensor_readings reader");
  check(m->diagnosis_writer, "diagnosis writer");

  m->waitset = dds_create_waitset(m->participant);
  check(dds_set_status_mask(m->grant_reader, DDS_DATA_AVAILABLE_STATUS), "status mask");
  check(dds_set_status_mask(m->readings_reader, DDS_DATA_AVAILABLE_STATUS), "status mask");
  check(dds_waitset_attach(m->waitset, m->grant_reader, 0), "waitset");
  check(dds_waitset_attach(m->waitset, m->readings_reader, 1), "waitset");

  m->report.token = o->token;
  m->report.protocol = fdisim_ctl_PROTOCOL_VERSION;
  snprintf(m->report.member, sizeof m->report.member, "%s", o->name);
  m->report.pid = (int64_t)getpid();
  gethostname(m->report.host, sizeof m->report.host - 1);
  host_id(m->report.host_id, sizeof m->report.host_id);
  m->report.steps._buffer = m->batch;
  m->report.steps._maximum = BATCH;
  m->report.steps._release = false;
  m->completed = -1;
  m->granted = -1;
  m->state = fdisim_ctl_GRANT_RUN;
}

/// Takes every grant and reading that arrived (PROTOCOL.md section 4: match by token, run id).
static void drain(Member* m) {
  void* samples[16];
  dds_sample_info_t infos[16];
  for (;;) {
    fdisim_ctl_Grant grants[16];
    memset(grants, 0, sizeof grants);
    for (int i = 0; i < 16; ++i) samples[i] = &grants[i];
    const dds_return_t n = dds_take(m->grant_reader, samples, infos, 16, 16);
    check(n, "take grants");
    for (int i = 0; i < n; ++i) {
      const fdisim_ctl_Grant* g = &grants[i];
      if (!infos[i].valid_data || g->token != m->o.token) continue;
      if (g->protocol != fdisim_ctl_PROTOCOL_VERSION) {
        m->state = fdisim_ctl_GRANT_ABORT;
        snprintf(m->reason, sizeof m->reason,
                 "the coordinator speaks fdisim protocol %u, this process %u", g->protocol,
                 fdisim_ctl_PROTOCOL_VERSION);
        continue;
      }
      m->announced = true;
      m->run_id = g->run_id;
      if (g->up_to_step > m->granted) m->granted = g->up_to_step;
      if (g->state != fdisim_ctl_GRANT_RUN) {
        m->state = g->state;
        snprintf(m->reason, sizeof m->reason, "%s", g->reason);
      }
    }
    for (int i = 0; i < n; ++i) fdisim_ctl_Grant_free(&grants[i], DDS_FREE_CONTENTS);
    if (n < 16) break;
  }
  for (;;) {
    fdisim_msg_SensorReadings r[16];
    for (int i = 0; i < 16; ++i) samples[i] = &r[i];
    const dds_return_t n = dds_take(m->readings_reader, samples, infos, 16, 16);
    check(n, "take sensor_readings");
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      if (m->announced && r[i].header.run_id != m->run_id) continue;  // another run
      const long long step = (long long)r[i].header.step;
      const int slot = (int)(step % STORE);
      m->store[slot] = r[i];
      m->stored[slot] = true;
      m->stored_step[slot] = step;
    }
    if (n < 16) break;
  }
}

static void wait_a_little(Member* m, dds_duration_t timeout) {
  dds_waitset_wait(m->waitset, NULL, 0, timeout);
  drain(m);
}

static void send(Member* m, uint8_t kind, int batch, const char* detail) {
  m->report.kind = kind;
  m->report.completed_step = m->completed;
  m->report.steps._length = (uint32_t)batch;
  snprintf(m->report.detail, sizeof m->report.detail, "%s", detail);
  check(dds_write(m->report_writer, &m->report), "report write");
}

static bool matched(const Member* m) {
  dds_publication_matched_status_t report, diagnosis;
  dds_subscription_matched_status_t grant, readings;
  check(dds_get_publication_matched_status(m->report_writer, &report), "status");
  check(dds_get_publication_matched_status(m->diagnosis_writer, &diagnosis), "status");
  check(dds_get_subscription_matched_status(m->grant_reader, &grant), "status");
  check(dds_get_subscription_matched_status(m->readings_reader, &readings), "status");
  return report.current_count >= 1 && grant.current_count >= 1 && readings.current_count >= 1 &&
         diagnosis.current_count >= 1;
}

static bool fail_join(const Member* m, const char* why) {
  fprintf(stderr, "%s: cannot join (domain %d, partition fdisim-%llu): %s\n", m->o.name,
          m->o.domain, m->o.token, why);
  return false;
}

// PROTOCOL.md section 4.1: match, learn the run id from the announcement, READY until granted.
static bool join(Member* m) {
  const double deadline = now_s() + m->o.join_timeout_s;
  while (!(m->announced && matched(m))) {
    if (now_s() > deadline) return fail_join(m, "no coordinator or peers");
    if (m->state != fdisim_ctl_GRANT_RUN) return fail_join(m, m->reason);
    wait_a_little(m, DDS_MSECS(20));
  }
  m->report.run_id = m->run_id;
  for (int i = 0; i < STORE; ++i) {  // samples of another run that came before the run id
    if (m->stored[i] && m->store[i].header.run_id != m->run_id) m->stored[i] = false;
  }
  double sent = 0;
  while (m->granted < 0 && m->state == fdisim_ctl_GRANT_RUN) {
    if (now_s() - sent >= 0.2) {
      send(m, fdisim_ctl_REPORT_READY, 0, "");
      sent = now_s();
    }
    if (now_s() > deadline) return fail_join(m, "no grant");
    wait_a_little(m, DDS_MSECS(20));
  }
  if (m->state != fdisim_ctl_GRANT_RUN) {
    char why[300];
    snprintf(why, sizeof why, "the run ended: %s", m->reason);
    return fail_join(m, why);
  }
  return true;
}

static int step_loop(Member* m) {
  const Options* o = &m->o;
  Scheme scheme = {.alpha = o->divider / o->base_rate_hz /
                            (o->time_constant_s + o->divider / o->base_rate_hz),
                   .threshold = o->threshold_radps,
                   .confirm = o->confirm_steps};
  int batch = 0;
  double last_report = now_s();
  for (long long k = 0; k <= o->last_step; k += o->divider) {
    const long long s = k - k % o->sensors_divider;  // same-step input (PROTOCOL.md 4.2)
    const int slot = (int)(s % STORE);
    for (;;) {
      if (m->state != fdisim_ctl_GRANT_RUN) {
        fprintf(stderr, "%s: run stopped after step %lld: %s\n", o->name, m->completed,
                m->reason);
        return m->state == fdisim_ctl_GRANT_END ? 0 : 1;
      }
      if (m->granted >= k && m->stored[slot] && m->stored_step[slot] == s) break;
      if (now_s() - last_report >= 0.1) {  // keep-alive while waiting
        char detail[64];
        snprintf(detail, sizeof detail, "waiting for step %lld", k);
        send(m, batch ? fdisim_ctl_REPORT_PROGRESS : fdisim_ctl_REPORT_WAITING, batch, detail);
        batch = 0;
        last_report = now_s();
      }
      wait_a_little(m, DDS_MSECS(100));
    }
    fdisim_msg_Diagnosis out;
    memset(&out, 0, sizeof out);
    scheme_step(&scheme, &m->store[slot], &out);
    out.header.run_id = m->run_id;
    out.header.step = (uint64_t)k;
    check(dds_write(m->diagnosis_writer, &out), "diagnosis write");
    Digest d = digest_start();  // step digest: one sample published at k
    digest_add(&d, diagnosis_digest(&out));
    m->batch[batch].step = k;
    m->batch[batch].digest = d.h;
    ++batch;
    m->completed = k + o->divider - 1 < o->last_step ? k + o->divider - 1 : o->last_step;
    if (batch >= BATCH || m->completed == o->last_step || k + o->divider > m->granted) {
      send(m, fdisim_ctl_REPORT_PROGRESS, batch, "");
      batch = 0;
      last_report = now_s();
    }
    drain(m);
  }
  send(m, fdisim_ctl_REPORT_FINISHED, 0, "");
  dds_wait_for_acks(m->diagnosis_writer, DDS_SECS(5));
  dds_wait_for_acks(m->report_writer, DDS_SECS(5));
  const double until = now_s() + 5;  // stay until the coordinator ends the run
  while (m->state == fdisim_ctl_GRANT_RUN && now_s() < until) wait_a_little(m, DDS_MSECS(50));
  printf("%s: finished step %lld (%s)\n", o->name, m->completed, m->reason);
  return m->state == fdisim_ctl_GRANT_ABORT ? 1 : 0;
}

int main(int argc, char** argv) {
  static Member m;  // large (the store): not on the stack
  m.o = parse(argc, argv);
  open_member(&m);
  const int rc = join(&m) ? step_loop(&m) : 1;
  dds_delete(m.participant);
  return rc;
}
