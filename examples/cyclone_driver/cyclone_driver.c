/* An example of a driver process written on Eclipse Cyclone DDS (C API), from the contract of
 * docs/protocol.md alone ("Writing your own driver process"): it takes the driver's role of a
 * lockstep run of a closed-loop scenario and steers the car to a lateral offset of TARGET_Y m
 * with a proportional law on the lateral position and the yaw angle.
 *
 *   cyclone_driver DOMAIN RUN_ID PARAMETER_HASH EXCHANGE_STEPS EXCHANGE_STEP_NS [LOG]
 *
 * PARAMETER_HASH, EXCHANGE_STEPS and EXCHANGE_STEP_NS are what `roadrig describe SCENARIO --json`
 * says. LOG (optional) receives "k delta_rad" with %.17g for every command sent, so that a test
 * can compare it with the plant's inputs.csv. Discovery settings come from CYCLONEDDS_URI (the
 * participant index must cover the ids Fast DDS takes: docs/fast-dds.md).
 * Exit 0 when the plant ended the run, 1 on a failure. */

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "dds/dds.h"
#include "roadrig.h"

/* The protocol's numbers, as roadrig.idl names them (idlc: roadrig_msg_k...). */
#define ROLE_PLANT roadrig_msg_kRolePlant
#define ROLE_DRIVER roadrig_msg_kRoleDriver
#define READY roadrig_msg_kCommandReady
#define START roadrig_msg_kCommandStart
#define END roadrig_msg_kCommandEnd
#define ABORT roadrig_msg_kCommandAbort
#define READS_STATE roadrig_msg_kReadsState
#define SOURCE_EXTERNAL roadrig_msg_kSourceExternal
#define STRENGTH 10u
#define TARGET_Y 1.0   /* m, to the left */
#define K_Y 0.02       /* rad per m of lateral error */
#define K_PSI 0.5      /* rad per rad of yaw */

static uint64_t g_instance;
static const char* g_run_id;
static int64_t g_step_ns;
static FILE* g_log;

/* Until `writer` has matched a reader (at most `timeout`): a volatile writer's samples reach only
 * the readers it has matched on its own side, which can come after the plant's side matched it
 * (and its start) on a busy machine. Blocks on a waitset. 1 once matched. */
static int await_reader(dds_entity_t participant, dds_entity_t writer, dds_duration_t timeout) {
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  const dds_entity_t ws = dds_create_waitset(participant);
  dds_waitset_attach(ws, writer, 0);
  const dds_time_t until = dds_time() + timeout;
  int matched = 0;
  for (;;) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0) {
      matched = 1;
      break;
    }
    if (dds_time() >= until) break;
    dds_waitset_wait_until(ws, NULL, 0, until);
  }
  dds_delete(ws);
  return matched;
}

static void header(roadrig_msg_CommonHeader* h, uint64_t k) {
  memset(h, 0, sizeof *h);
  snprintf(h->run_id, sizeof h->run_id, "%s", g_run_id);
  h->step = k;
  h->sim_time_ns = (int64_t)k * g_step_ns;
  h->source_id = ROLE_DRIVER;
}

/* The law: steer towards Y = TARGET_Y, straightening the yaw. */
static double law(const roadrig_msg_VehicleState* s) {
  const double y = s->state[0], psi = s->state[4];
  double delta = K_Y * (TARGET_Y - y) - K_PSI * psi;
  if (delta > 0.1) delta = 0.1;
  if (delta < -0.1) delta = -0.1;
  return delta;
}

static int send_command(dds_entity_t writer, uint64_t k, double delta) {
  roadrig_msg_DriverCommand c;
  memset(&c, 0, sizeof c);
  header(&c.header, k);
  c.delta_rad = delta;
  c.steering_wheel_angle_rad = 0.0;
  c.ownership_strength = STRENGTH;
  if (g_log != NULL) fprintf(g_log, "%" PRIu64 " %.17g\n", k, delta);
  return dds_write(writer, &c) == DDS_RETCODE_OK ? 0 : -1;
}

int main(int argc, char** argv) {
  if (argc < 6) {
    fprintf(stderr,
            "usage: cyclone_driver DOMAIN RUN_ID PARAMETER_HASH EXCHANGE_STEPS EXCHANGE_STEP_NS "
            "[LOG]\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  g_run_id = argv[2];
  const char* hash = argv[3];
  const uint64_t steps = strtoull(argv[4], NULL, 10);
  g_step_ns = strtoll(argv[5], NULL, 10);
  g_log = argc > 6 ? fopen(argv[6], "w") : NULL;
  srand((unsigned)time(NULL) ^ (unsigned)getpid());
  g_instance = (((uint64_t)rand() << 40) ^ ((uint64_t)rand() << 16) ^ (uint64_t)rand()) | 1u;

  char partition_name[64];
  snprintf(partition_name, sizeof partition_name, "roadrig.%s", g_run_id);
  const char* partitions[] = {partition_name};
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_driver: no participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  dds_qos_t* pq = dds_create_qos();
  dds_qset_partition(pq, 1, partitions);
  const dds_entity_t publisher = dds_create_publisher(participant, pq, NULL);
  const dds_entity_t subscriber = dds_create_subscriber(participant, pq, NULL);
  dds_delete_qos(pq);

  const dds_entity_t t_state =
      dds_create_topic(participant, &roadrig_msg_VehicleState_desc, "roadrig/state", NULL, NULL);
  const dds_entity_t t_driver =
      dds_create_topic(participant, &roadrig_msg_DriverCommand_desc, "roadrig/driver", NULL, NULL);
  const dds_entity_t t_control =
      dds_create_topic(participant, &roadrig_msg_RunControl_desc, "roadrig/control", NULL, NULL);

  /* The QoS of deploy/qos/local.xml: the lockstep reader, the driver writer (exclusive
   * ownership, MANUAL_BY_TOPIC liveliness of 200 ms), the control topic (transient local). */
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t states = dds_create_reader(subscriber, t_state, q, NULL);
  dds_qset_ownership(q, DDS_OWNERSHIP_EXCLUSIVE);
  dds_qset_ownership_strength(q, STRENGTH);
  dds_qset_liveliness(q, DDS_LIVELINESS_MANUAL_BY_TOPIC, DDS_MSECS(200));
  const dds_entity_t commands = dds_create_writer(publisher, t_driver, q, NULL);
  dds_delete_qos(q);
  q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t control_out = dds_create_writer(publisher, t_control, q, NULL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 32);
  /* Not its own messages: Cyclone hands a participant's samples to its own readers too. */
  dds_qset_ignorelocal(q, DDS_IGNORELOCAL_PARTICIPANT);
  const dds_entity_t control_in = dds_create_reader(subscriber, t_control, q, NULL);
  dds_delete_qos(q);
  if (states < 0 || commands < 0 || control_out < 0 || control_in < 0) {
    fprintf(stderr, "cyclone_driver: cannot create the endpoints\n");
    return 1;
  }

  /* Ready, repeated until the plant starts the run with this instance admitted. */
  roadrig_msg_RunControl ready;
  memset(&ready, 0, sizeof ready);
  header(&ready.header, 0);
  ready.command = READY;
  snprintf(ready.parameter_hash_sha256, sizeof ready.parameter_hash_sha256, "%s", hash);
  ready.exchange_steps = steps;
  ready.exchange_step_ns = g_step_ns;
  ready.reads = READS_STATE;
  ready.clock = roadrig_msg_kClockLockstep;
  ready.instance = g_instance;
  gethostname(ready.host, sizeof ready.host - 1);
  ready.pid = (uint32_t)getpid();
  ready.since_ns = (int64_t)dds_time();
  /* What it is (protocol 3): the plant's record of who steered names it. */
  snprintf(ready.name, sizeof ready.name, "cyclone_driver");
  snprintf(ready.vendor, sizeof ready.vendor, "roadrig examples");
  snprintf(ready.version, sizeof ready.version, "1");
  ready.inputs_source = SOURCE_EXTERNAL;
  dds_write(control_out, &ready);

  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t control_cond = dds_create_readcondition(control_in, DDS_ANY_STATE);
  const dds_entity_t state_cond = dds_create_readcondition(states, DDS_ANY_STATE);
  dds_waitset_attach(waitset, control_cond, 0);
  dds_waitset_attach(waitset, state_cond, 1);

  int started = 0, ended = 0;
  uint64_t answered = 0; /* commands 0..answered-1 sent */
  const dds_time_t give_up = dds_time() + DDS_SECS(30);
  void* samples[32] = {0};
  dds_sample_info_t infos[32];
  dds_time_t last_write = dds_time();
  dds_time_t last_ready = dds_time();
  while (!ended) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(50));
    /* The control topic: the plant's start and end. */
    for (;;) {
      samples[0] = NULL;
      const dds_return_t n = dds_take(control_in, samples, infos, 32, 32);
      if (n <= 0) break;
      for (int i = 0; i < n; ++i) {
        const roadrig_msg_RunControl* c = samples[i];
        if (!infos[i].valid_data || c->header.source_id != ROLE_PLANT) continue;
        if (c->command == START && !started) {
          for (int a = 0; a < 16; ++a) started |= c->admitted[a] == g_instance;
          if (!started) {
            fprintf(stderr, "cyclone_driver: the plant started without this driver\n");
            return 1;
          }
          if (!await_reader(participant, commands, DDS_SECS(10))) {
            fprintf(stderr, "cyclone_driver: no reader of the driver topic matched within 10 s\n");
            return 1;
          }
          /* The commands of steps 0 and 1, for x_0, before any state comes. */
          roadrig_msg_VehicleState rest;
          memset(&rest, 0, sizeof rest);
          send_command(commands, 0, law(&rest));
          send_command(commands, 1, law(&rest));
          answered = 2;
          last_write = dds_time();
        }
        if (c->command == END || c->command == ABORT) ended = c->command;
      }
      dds_return_loan(control_in, samples, n);
    }
    if (!started) {
      if (dds_time() > give_up) {
        fprintf(stderr, "cyclone_driver: no start of the plant within 30 s\n");
        return 1;
      }
      /* The plant may have missed it: announce again, every 250 ms (not faster: the control
       * topic's readers keep the last 32 messages of all writers together). */
      if (dds_time() - last_ready > DDS_MSECS(250)) {
        dds_write(control_out, &ready);
        last_ready = dds_time();
      }
      /* No state is answered before the start: any there (another run's) is dropped, or the
       * waitset would wake at once, again and again. */
      samples[0] = NULL;
      const dds_return_t n = dds_take(states, samples, infos, 32, 32);
      if (n > 0) dds_return_loan(states, samples, n);
      continue;
    }
    /* The states: the state of step k is answered with the command of step k + 1. */
    for (;;) {
      samples[0] = NULL;
      const dds_return_t n = dds_take(states, samples, infos, 32, 32);
      if (n <= 0) break;
      for (int i = 0; i < n; ++i) {
        const roadrig_msg_VehicleState* s = samples[i];
        if (!infos[i].valid_data) continue;
        const uint64_t next = s->header.step + 1;
        if (next < answered || next > steps) continue; /* answered already, or the last state */
        send_command(commands, next, law(s));
        answered = next + 1;
        last_write = dds_time();
      }
      dds_return_loan(states, samples, n);
    }
    /* MANUAL_BY_TOPIC liveliness while waiting: assert it every 50 ms. */
    if (dds_time() - last_write > DDS_MSECS(50)) {
      dds_assert_liveliness(commands);
      last_write = dds_time();
    }
  }
  if (g_log != NULL) fclose(g_log);
  dds_delete(participant);
  printf("cyclone_driver: %s after %" PRIu64 " commands\n", ended == END ? "the plant ended the run" : "the plant aborted the run", answered);
  return ended == END ? 0 : 1;
}
