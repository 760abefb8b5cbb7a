/* A reader of the state topic on Eclipse Cyclone DDS (Debian's cyclonedds), without DDS
 * Security, for the security tests: joins DOMAIN, reads PREFIX/state in the partition of RUN_ID
 * for SECONDS and prints "states N". Against an unsecured run it gets the states (the test's
 * control); against a secured one it must get none.
 *   cyclone_reader DOMAIN RUN_ID SECONDS [PREFIX]
 * Its discovery settings (participant index, loopback) come from CYCLONEDDS_URI, which the
 * test sets. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "roadrig.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: cyclone_reader DOMAIN RUN_ID SECONDS [PREFIX]\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  char partition[64];
  snprintf(partition, sizeof partition, "roadrig.%s", argv[2]);
  const int seconds = atoi(argv[3]);
  char topic_name[64];
  snprintf(topic_name, sizeof topic_name, "%s/state", argc > 4 ? argv[4] : "roadrig");

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_reader: no participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t topic =
      dds_create_topic(participant, &roadrig_msg_VehicleState_desc, topic_name, NULL, NULL);
  dds_qos_t* sub_qos = dds_create_qos();
  const char* partitions[] = {partition};
  dds_qset_partition(sub_qos, 1, partitions);
  const dds_entity_t subscriber = dds_create_subscriber(participant, sub_qos, NULL);
  dds_delete_qos(sub_qos);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t reader = dds_create_reader(subscriber, topic, qos, NULL);
  dds_delete_qos(qos);
  if (topic < 0 || subscriber < 0 || reader < 0) {
    fprintf(stderr, "cyclone_reader: cannot create the reader\n");
    return 1;
  }
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t readcond = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, readcond, reader);
  long n = 0;
  const dds_time_t end = dds_time() + DDS_SECS(seconds);
  void* samples[64] = {0};
  dds_sample_info_t infos[64];
  while (dds_time() < end) {
    dds_waitset_wait_until(waitset, NULL, 0, end);
    for (;;) {
      samples[0] = NULL;
      const dds_return_t got = dds_take(reader, samples, infos, 64, 64);
      if (got <= 0) break;
      for (int i = 0; i < got; ++i) n += infos[i].valid_data ? 1 : 0;
      dds_return_loan(reader, samples, got);
    }
  }
  printf("states %ld\n", n);
  dds_delete(participant);
  return 0;
}
