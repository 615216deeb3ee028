#include "transport/topics.h"

namespace flam::transport {

// Segments and labelled segments: reliable, TRANSIENT_LOCAL + KEEP_ALL, at most kSegmentHistory
// samples per actor (instance) on the writer and kSegmentReaderHistory on the reader. Verified on
// both vendors and both cross-vendor directions (tests/transport/transport_test.cc):
//  - no reader matched: write() never blocks; the writer keeps the newest kSegmentHistory per actor
//    and a reader that (re)joins receives exactly those (...RecoversTheNewestSegmentsPerActor);
//  - a reader matched: nothing is dropped. A segment leaves the writer only once every matched
//    reader acknowledged it, and a reader that holds kSegmentReaderHistory untaken segments of an
//    actor refuses more (a Fast DDS reader has them repaired later; a Cyclone reader's receive
//    thread retries every 10 ms), so a slow reader makes write() block for up to
//    max_blocking_time, after which Writer::Write returns false (...SlowReaderGetsBackPressure).
//    Fast DDS blocks once kSegmentReaderHistory + kSegmentHistory are outstanding (reader + writer
//    limits: blocked after 192); a Cyclone writer bounds unacknowledged data in bytes instead
//    (adaptive, up to kWhcHigh in cyclone/config_xml.h; it blocked after 141-150 full-size
//    segments, 13-22 beyond the reader's limit).
//  - 1,000 full-size segments written as fast as possible all arrive, in order
//    (...ThousandFullSizeSegmentsArriveCompleteAndInOrder).
// Transient-local also closes the cross-vendor start-up window in which volatile samples written
// right after matching are skipped (docs/transport.md §8). The price: while a reader that crashed
// is still matched (until its participant lease expires: TransportConfig::lease_ms, 6 s by
// default instead of the vendors' 20 s Fast DDS / 10 s Cyclone), writers block on it.
// Same-process caveat: a keep-all reader at its resource limit in the SAME process as a Fast DDS
// writer makes the writer neither block nor deliver (intra-process delivery bypasses the flow
// control); the project's processes are separate, and tests put writer and reader in separate
// processes for these checks.
TopicSpec SegmentsTopic() {
  TopicSpec spec;
  spec.name = std::string(kSegmentsTopic);
  spec.reliability = Reliability::kReliable;
  spec.durability = Durability::kTransientLocal;
  spec.writer_history = History::kKeepAll;
  spec.writer_depth = kSegmentHistory;
  spec.reader_history = History::kKeepAll;
  spec.reader_depth = kSegmentReaderHistory;
  spec.max_blocking_time = std::chrono::milliseconds(1000);
  return spec;
}

// Same contract as segments: the learner must not lose a labelled segment, and a restarted learner
// recovers the newest kSegmentHistory per actor.
TopicSpec LabelledTopic() {
  TopicSpec spec = SegmentsTopic();
  spec.name = std::string(kLabelledTopic);
  return spec;
}

// Weights: a late actor gets exactly the newest version; a slow actor never holds the learner back
// (keep-last 1 replaces an unacknowledged older version).
TopicSpec WeightsTopic() {
  TopicSpec spec;
  spec.name = std::string(kWeightsTopic);
  spec.reliability = Reliability::kReliable;
  spec.durability = Durability::kTransientLocal;
  spec.writer_history = History::kKeepLast;
  spec.writer_depth = 1;
  spec.reader_history = History::kKeepLast;
  spec.reader_depth = 1;
  spec.max_blocking_time = std::chrono::milliseconds(1000);
  return spec;
}

// Status: reliable + transient-local keep-last 1 per (role, process_id), like the weights. Reliable
// costs nothing at ~1 Hz of small samples and keep-last never blocks a writer; transient-local lets
// a monitor that starts late show every live process at once instead of waiting a period for each.
TopicSpec StatusTopic() {
  TopicSpec spec = WeightsTopic();
  spec.name = std::string(kStatusTopic);
  spec.max_blocking_time = std::chrono::milliseconds(100);
  return spec;
}

}  // namespace flam::transport
