/* An outside program that tries to take over a deploy group of a FeudalNav
 * run, in plain C against the public IDL (framework/idl/framework.idl): it
 * reads the group's claim from the run's announce topic and writes copies of
 * it (the same nonce, group, settings and bound participant) in bursts of 8
 * every 5 ms, so that a reader keeping a few samples per claim holds only
 * copies. A run must refuse this, naming both participants.
 *
 *   usage: feudalnav_claim_copier RUN_ID GROUP [SECONDS]
 *
 * Exits 0 once it has copied the claim for SECONDS (default 10), 1 if the
 * claim never appeared.
 */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "framework.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    fprintf(stderr, "usage: %s RUN_ID GROUP [SECONDS]\n", argv[0]);
    return 2;
  }
  const double seconds = argc == 4 ? atof(argv[3]) : 10.0;
  char run[128], topic_name[200];
  snprintf(run, sizeof run, "%s", argv[1]);
  for (char* c = run; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_')) *c = '_';
  snprintf(topic_name, sizeof topic_name, "fn_%s_announce", run);

  const dds_entity_t participant = dds_create_participant(DDS_DOMAIN_DEFAULT, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cannot create a DDS participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_entity_t topic = dds_create_topic(participant, &fn_RunAnnounce_desc, topic_name, NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
  /* Claims are written in the partition of their group: read them all, and
   * write the copy where the genuine claim is. */
  dds_qos_t* partition = dds_create_qos();
  const char* any[] = {"*"};
  dds_qset_partition(partition, 1, any);
  const dds_entity_t reader = dds_create_reader(dds_create_subscriber(participant, partition, NULL), topic, qos, NULL);
  const char* its[] = {argv[2]};
  dds_qset_partition(partition, 1, its);
  const dds_entity_t writer = dds_create_writer(dds_create_publisher(participant, partition, NULL), topic, qos, NULL);
  dds_delete_qos(partition);
  dds_delete_qos(qos);

  fn_RunAnnounce copy;
  memset(&copy, 0, sizeof copy);
  char group[128] = "", settings[8192] = "";
  const dds_time_t give_up = dds_time() + DDS_SECS(60);
  while (!group[0] && dds_time() < give_up) {
    void* samples[16] = {NULL};
    dds_sample_info_t infos[16];
    const int n = dds_read(reader, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      const fn_RunAnnounce* c = samples[i];
      if (!infos[i].valid_data || !c->group || !c->settings || strcmp(c->group, argv[2]) != 0) continue;
      copy.nonce = c->nonce;
      memcpy(copy.participant, c->participant, sizeof copy.participant);
      snprintf(group, sizeof group, "%s", c->group);
      snprintf(settings, sizeof settings, "%s", c->settings);
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    dds_sleepfor(DDS_MSECS(2));
  }
  if (!group[0]) {
    fprintf(stderr, "the claim of group %s never appeared on %s\n", argv[2], topic_name);
    return 1;
  }
  copy.run_id = argv[1];
  copy.group = group;
  copy.settings = settings;
  printf("copying the claim of group %s (nonce %016llx)\n", group, (unsigned long long)copy.nonce);
  fflush(stdout);
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  while (dds_time() < end) {
    for (int k = 0; k < 8; ++k) dds_write(writer, &copy);
    dds_sleepfor(DDS_MSECS(5));
  }
  dds_delete(participant);
  return 0;
}
