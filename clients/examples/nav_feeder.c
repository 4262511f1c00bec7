/* nav_feeder: a minimal stand-alone vehicle stack on Cyclone DDS's C API.
 * Publishes NavState for one vehicle (moving along +x, 2 m left of the
 * line y = 0, at 0.5 m/s) every 0.125 s and prints the YawRateReferences
 * guidance_server sends back. Usage: nav_feeder [domain] [vehicle_id] [samples]
 * Needs a guidance_server and a mission for the vehicle on that domain
 * (docs/integration.md, also how to build it outside mpcg's tree). It waits
 * until the server's reader and writer are matched before the first sample
 * (a sample written before discovery is lost) and stamps every sample with
 * the wall clock to the nanosecond (the server checks the stamps against
 * seq x Ts). Exits 0 once it got at least one reference. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "mpcg_idl/cyclone/mpcg.h"

/* Loopback only, unicast discovery: the configuration mpcg's processes use. */
static const char* kLoopback =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface "
    "address=\"127.0.0.1\"/></Interfaces><AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>31"
    "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
    "</Domain></CycloneDDS>";

static const double kSampleTime = 0.125; /* s, the guidance's Ts */
static const int kDiscoveryTimeoutMs = 10000;

static void usage(FILE* out) {
  fprintf(out,
          "Usage: nav_feeder [domain] [vehicle_id] [samples]\n"
          "  domain      DDS domain 0-232 (default 0)\n"
          "  vehicle_id  the vehicle's id, the key of its NavState (default asv-1)\n"
          "  samples     NavState samples to send, one every %g s (default 40)\n"
          "Publishes NavState on Cyclone DDS (loopback) and prints the YawRateReferences a\n"
          "guidance_server sends back; exits 0 once it got at least one.\n",
          kSampleTime);
}

/* The wall clock as a message stamp, to the nanosecond. */
static void wall_stamp(int64_t* sec, uint32_t* nanosec) {
  struct timespec now;
  clock_gettime(CLOCK_REALTIME, &now);
  *sec = (int64_t)now.tv_sec;
  *nanosec = (uint32_t)now.tv_nsec;
}

/* Waits until the writer has a matched reader and the reader a matched
 * writer (guidance_server's), at most kDiscoveryTimeoutMs: 0 when matched. */
static int wait_for_match(dds_entity_t writer, dds_entity_t reader) {
  for (int waited = 0; waited < kDiscoveryTimeoutMs; waited += 10) {
    dds_publication_matched_status_t publication;
    dds_subscription_matched_status_t subscription;
    if (dds_get_publication_matched_status(writer, &publication) == DDS_RETCODE_OK &&
        dds_get_subscription_matched_status(reader, &subscription) == DDS_RETCODE_OK &&
        publication.current_count > 0 && subscription.current_count > 0) {
      return 0;
    }
    dds_sleepfor(DDS_MSECS(10));
  }
  return -1;
}

/* The QoS of the streaming topics (docs/integration.md): every policy set. */
static dds_qos_t* stream_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_deadline(qos, DDS_MSECS(500));
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(1));
  dds_qset_data_representation(qos, 1, &xcdr1);
  return qos;
}

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      usage(stdout);
      return 0;
    }
  }
  if (argc > 4) {
    usage(stderr);
    return 2;
  }
  const dds_domainid_t domain = argc > 1 ? (dds_domainid_t)atoi(argv[1]) : 0;
  const char* vehicle = argc > 2 ? argv[2] : "asv-1";
  const int samples = argc > 3 ? atoi(argv[3]) : 40;
  dds_entity_t d = dds_create_domain(domain, kLoopback);
  dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (d < 0 || participant < 0) {
    fprintf(stderr, "nav_feeder: no participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  dds_entity_t nav_topic =
      dds_create_topic(participant, &mpcg_NavState_desc, "mpcg/nav_state", NULL, NULL);
  dds_entity_t ref_topic = dds_create_topic(participant, &mpcg_YawRateReference_desc,
                                            "mpcg/yaw_rate_reference", NULL, NULL);
  dds_qos_t* qos = stream_qos();
  dds_entity_t writer = dds_create_writer(participant, nav_topic, qos, NULL);
  /* References are exclusive (hot standby): the strongest live server's only.
     A shared reader would not match them. */
  dds_qset_ownership(qos, DDS_OWNERSHIP_EXCLUSIVE);
  dds_entity_t reader = dds_create_reader(participant, ref_topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0 || reader < 0) {
    fprintf(stderr, "nav_feeder: no writer or reader: %s\n",
            dds_strretcode(writer < 0 ? writer : reader));
    return 1;
  }
  if (wait_for_match(writer, reader) != 0) {
    fprintf(stderr, "nav_feeder: no guidance_server matched on domain %d within %d s\n",
            (int)domain, kDiscoveryTimeoutMs / 1000);
    return 1;
  }

  int references = 0;
  for (int k = 0; k < samples; ++k) {
    mpcg_NavState nav;
    memset(&nav, 0, sizeof nav);
    strncpy(nav.vehicle_id, vehicle, sizeof nav.vehicle_id - 1);
    wall_stamp(&nav.stamp.sec, &nav.stamp.nanosec);
    nav.seq = (uint64_t)k;
    nav.x = 0.5 * kSampleTime * k;
    nav.y = 2.0;
    nav.u = 0.5;
    nav.source = mpcg_NAV_SOURCE_SIMULATOR;
    nav.quality = 1.0;
    dds_write(writer, &nav);
    dds_sleepfor((dds_duration_t)(kSampleTime * 1e9));

    void* buffer[8] = {NULL};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_take(reader, buffer, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      const mpcg_YawRateReference* ref = buffer[i];
      if (!infos[i].valid_data || strcmp(ref->vehicle_id, vehicle) != 0) continue;
      ++references;
      printf("seq %3llu  line %d  d %+.3f m  beta %+.3f rad  r_ref %+.4f rad/s  status %d\n",
             (unsigned long long)ref->seq, ref->active_line, ref->d, ref->beta, ref->r_ref,
             (int)ref->solver_status);
    }
    if (n > 0) dds_return_loan(reader, buffer, n);
  }
  printf("nav_feeder: %d references for '%s'\n", references, vehicle);
  dds_delete(participant);
  dds_delete(d);
  return references > 0 ? 0 : 1;
}
