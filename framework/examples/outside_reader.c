/* An outside program watching a FeudalNav run over DDS, in plain C against the
 * public IDL (framework/idl/framework.idl, compiled by idlc): no FeudalNav code.
 *
 *   usage: feudalnav_outside_reader RUN_ID [SECONDS]
 *
 * It finds the run's topics the way any DDS tool does, from the built-in
 * DCPSPublication topic (every writer's topic and type name), prints them,
 * then reads the run's announcements (fn::RunAnnounce), lockstep records
 * (fn::ActorDone) and image channels (fn::Image) for SECONDS (default 5) and
 * prints a line per sample. Its readers keep the last 16 samples, so a slow
 * reader never holds up the run's reliable writers (a keep-all reader that
 * stops taking would: docs/FRAMEWORK.md, "Writes with a deadline").
 * Topic names, types and QoS: docs/FRAMEWORK.md, "Topics".
 */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "framework.h"

#define MAX_TOPICS 64

struct watched {
  char name[256];
  const dds_topic_descriptor_t* desc;
  dds_entity_t reader;
};

static const dds_topic_descriptor_t* descriptor_of(const char* type_name) {
  if (strcmp(type_name, "fn::Image") == 0) return &fn_Image_desc;
  if (strcmp(type_name, "fn::ActorDone") == 0) return &fn_ActorDone_desc;
  if (strcmp(type_name, "fn::RunAnnounce") == 0) return &fn_RunAnnounce_desc;
  return NULL; /* other types are listed, not read */
}

/* Strings in samples come from the network: print at most 64 characters. */
static const char* shown(const char* s) { return s ? s : "(null)"; }

static void print_sample(const struct watched* w, const void* sample) {
  if (w->desc == &fn_Image_desc) {
    const fn_Image* m = sample;
    printf("image %s episode %llu tick %u %ux%ux%u\n", w->name, (unsigned long long)m->stamp.episode,
           (unsigned)m->stamp.tick, (unsigned)m->width, (unsigned)m->height, (unsigned)m->channels);
  } else if (w->desc == &fn_ActorDone_desc) {
    const fn_ActorDone* m = sample;
    printf("done %s actor %.64s episode %llu tick %u outputs %llx%s\n", w->name, shown(m->actor),
           (unsigned long long)m->stamp.episode, (unsigned)m->stamp.tick, (unsigned long long)m->outputs_written,
           m->end_episode ? " end" : "");
  } else {
    const fn_RunAnnounce* m = sample;
    printf("announce %s group %.64s nonce %016llx\n", w->name, shown(m->group), (unsigned long long)m->nonce);
  }
}

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    fprintf(stderr, "usage: %s RUN_ID [SECONDS]\n", argv[0]);
    return 2;
  }
  const double seconds = argc == 3 ? atof(argv[2]) : 5.0;
  /* A run's topics: fn_<run>_... and its taps fn_tap_<run>_... (the run id made
   * topic-safe: characters other than letters, digits and '_' become '_'). */
  char run[128], prefix[160], tap_prefix[160];
  snprintf(run, sizeof run, "%s", argv[1]);
  for (char* c = run; *c; ++c)
    if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || *c == '_')) *c = '_';
  snprintf(prefix, sizeof prefix, "fn_%s_", run);
  snprintf(tap_prefix, sizeof tap_prefix, "fn_tap_%s_", run);

  const dds_entity_t participant = dds_create_participant(DDS_DOMAIN_DEFAULT, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cannot create a DDS participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_entity_t publications = dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 16);
  /* Claims and lockstep records are written in the partition of their deploy
   * group, frames in the default one: a subscriber in partition "*" reads all. */
  dds_qos_t* any_partition = dds_create_qos();
  const char* star[] = {"*"};
  dds_qset_partition(any_partition, 1, star);
  const dds_entity_t subscriber = dds_create_subscriber(participant, any_partition, NULL);
  dds_delete_qos(any_partition);
  dds_qos_t* announce_qos = dds_create_qos();
  dds_copy_qos(announce_qos, qos);
  dds_qset_durability(announce_qos, DDS_DURABILITY_TRANSIENT_LOCAL); /* earlier claims too */

  struct watched topics[MAX_TOPICS];
  int n_topics = 0;
  const dds_time_t end = dds_time() + (dds_duration_t)(seconds * 1e9);
  while (dds_time() < end) {
    void* samples[16] = {NULL};
    dds_sample_info_t infos[16];
    const int n = dds_take(publications, samples, infos, 16, 16);
    for (int i = 0; i < n; ++i) {
      const dds_builtintopic_endpoint_t* ep = samples[i];
      if (!infos[i].valid_data || !ep->topic_name || !ep->type_name) continue;
      if (strncmp(ep->topic_name, prefix, strlen(prefix)) != 0 &&
          strncmp(ep->topic_name, tap_prefix, strlen(tap_prefix)) != 0)
        continue;
      int known = 0;
      for (int k = 0; k < n_topics; ++k) known |= strcmp(topics[k].name, ep->topic_name) == 0;
      if (known || n_topics == MAX_TOPICS || strlen(ep->topic_name) >= sizeof topics[0].name) continue;
      struct watched* w = &topics[n_topics++];
      snprintf(w->name, sizeof w->name, "%s", ep->topic_name);
      w->desc = descriptor_of(ep->type_name);
      w->reader = 0;
      printf("topic %s type %s\n", ep->topic_name, ep->type_name);
      if (w->desc) {
        const dds_entity_t t = dds_create_topic(participant, w->desc, w->name, NULL, NULL);
        const int announce = w->desc == &fn_RunAnnounce_desc;
        w->reader = t < 0 ? t : dds_create_reader(subscriber, t, announce ? announce_qos : qos, NULL);
        if (w->reader < 0) fprintf(stderr, "cannot read %s: %s\n", w->name, dds_strretcode(w->reader));
      }
    }
    if (n > 0) dds_return_loan(publications, samples, n);
    for (int k = 0; k < n_topics; ++k) {
      if (topics[k].reader <= 0) continue;
      void* data[16] = {NULL};
      dds_sample_info_t info[16];
      const int m = dds_take(topics[k].reader, data, info, 16, 16);
      for (int i = 0; i < m; ++i)
        if (info[i].valid_data) print_sample(&topics[k], data[i]);
      if (m > 0) dds_return_loan(topics[k].reader, data, m);
    }
    fflush(stdout);
    dds_sleepfor(DDS_MSECS(5));
  }
  dds_delete_qos(qos);
  dds_delete_qos(announce_qos);
  dds_delete(participant);
  return 0;
}
