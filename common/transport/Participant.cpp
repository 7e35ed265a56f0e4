#include "common/transport/Participant.hpp"

#include "common/Error.hpp"
#include "Fsi.h"

#include <dds/dds.h>

#include <cstdlib>
#include <cstring>
#include <vector>

namespace fsi::transport {

const char* processName(Role p) {
  switch (p) {
  case Role::Coupler: return "fsi-coupler";
  case Role::Fluid: return "fsi-fluid";
  case Role::Structure: return "fsi-structure";
  }
  return "?";
}

const char* roleKey(Role p) {
  switch (p) {
  case Role::Coupler: return "coupler";
  case Role::Fluid: return "fluid";
  case Role::Structure: return "structure";
  }
  return "?";
}

const char* actionName(Action a) {
  switch (a) {
  case Action::Advance: return "advance";
  case Action::Repeat: return "repeat";
  case Action::Accept: return "accept";
  case Action::Stop: return "stop";
  case Action::Checkpoint: return "checkpoint";
  }
  return "?";
}

std::string loopbackConfigPath() { return FSI_DDS_CONFIG_PATH; }

void useLoopbackConfigUnlessSet() {
  if (std::getenv("CYCLONEDDS_URI") == nullptr)
    ::setenv("CYCLONEDDS_URI", ("file://" + loopbackConfigPath()).c_str(), 1);
}

namespace {

void check(dds_return_t rc, const char* what) {
  FSI_CHECK(rc >= 0, "DDS: ", what, " failed: ", dds_strretcode(rc));
}

dds_entity_t checkEntity(dds_entity_t e, const char* what) {
  FSI_CHECK(e > 0, "DDS: cannot create ", what, ": ", dds_strretcode(e));
  return e;
}

/// QoS of every coupling topic: reliable, transient-local (late joiners get what was sent),
/// keep-last with a depth far above the one or two samples in flight per topic. Cyclone DDS gives
/// a late-joining reader the samples of the writer's durability-service history (default depth 1),
/// so writers keep `depth` samples there too: a solver whose reader matches the coupler's writer
/// only after the commands to both solvers were written still gets its own.
dds_qos_t* dataQos(int depth, bool writer) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  if (writer)
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  return qos;
}

// ---- conversions between the C++ value types and the IDL C types -------------------------

char* cstr(const std::string& s) { return const_cast<char*>(s.c_str()); }

fsi_Header toC(const Header& h) { return fsi_Header{cstr(h.runId), h.window, h.iteration}; }
Header fromC(const fsi_Header& h) { return Header{h.run_id ? h.run_id : "", h.window, h.iteration}; }

fsi_BodyKinematics toC(const BodyKinematics& k) {
  return fsi_BodyKinematics{cstr(k.body), k.theta, k.omega, k.alpha, k.atStop};
}
BodyKinematics fromC(const fsi_BodyKinematics& k) {
  return BodyKinematics{k.body ? k.body : "", k.theta, k.omega, k.alpha, k.at_stop};
}
fsi_BodyLoads toC(const BodyLoads& l) {
  fsi_BodyLoads c{};
  c.body = cstr(l.body);
  c.moment_pressure = l.momentPressure;
  c.moment_viscous = l.momentViscous;
  for (int i = 0; i < 3; ++i) c.force[i] = l.force[i];
  return c;
}
BodyLoads fromC(const fsi_BodyLoads& c) {
  return BodyLoads{c.body ? c.body : "", c.moment_pressure, c.moment_viscous, {c.force[0], c.force[1], c.force[2]}};
}

template <class Seq, class CElem, class Elem>
void fillSeq(Seq& seq, std::vector<CElem>& storage, const std::vector<Elem>& items) {
  storage.clear();
  for (const auto& i : items) storage.push_back(toC(i));
  seq._maximum = seq._length = static_cast<uint32_t>(storage.size());
  seq._buffer = storage.data();
  seq._release = false;
}

template <class Elem, class Seq> std::vector<Elem> readSeq(const Seq& seq) {
  std::vector<Elem> out;
  out.reserve(seq._length);
  for (uint32_t i = 0; i < seq._length; ++i) out.push_back(fromC(seq._buffer[i]));
  return out;
}

} // namespace

/// Mapping of each C++ message type to its IDL C type and conversions.
template <class T> struct Traits;

template <> struct Traits<Command> {
  using C = fsi_Command;
  static const dds_topic_descriptor_t* desc() { return &fsi_Command_desc; }
  struct Scratch { std::vector<fsi_BodyKinematics> k; std::vector<fsi_BodyLoads> l; };
  static C toC(const Command& m, Scratch& s) {
    C c{};
    c.header = transport::toC(m.header);
    c.target = static_cast<fsi_Participant>(m.target);
    c.action = static_cast<fsi_Action>(m.action);
    c.t = m.t;
    c.dt = m.dt;
    fillSeq(c.kinematics, s.k, m.kinematics);
    fillSeq(c.loads, s.l, m.loads);
    c.kinematics_from_structure = m.kinematicsFromStructure;
    return c;
  }
  static Command fromC(const C& c) {
    Command m;
    m.header = transport::fromC(c.header);
    m.target = static_cast<Role>(c.target);
    m.action = static_cast<Action>(c.action);
    m.t = c.t;
    m.dt = c.dt;
    m.kinematics = readSeq<BodyKinematics>(c.kinematics);
    m.loads = readSeq<BodyLoads>(c.loads);
    m.kinematicsFromStructure = c.kinematics_from_structure;
    return m;
  }
};

template <> struct Traits<Kinematics> {
  using C = fsi_Kinematics;
  static const dds_topic_descriptor_t* desc() { return &fsi_Kinematics_desc; }
  struct Scratch { std::vector<fsi_BodyKinematics> k; };
  static C toC(const Kinematics& m, Scratch& s) {
    C c{};
    c.header = transport::toC(m.header);
    fillSeq(c.bodies, s.k, m.bodies);
    c.long_operation_seconds = m.longOperationSeconds;
    return c;
  }
  static Kinematics fromC(const C& c) {
    return Kinematics{transport::fromC(c.header), readSeq<BodyKinematics>(c.bodies), c.long_operation_seconds};
  }
};

template <> struct Traits<Loads> {
  using C = fsi_Loads;
  static const dds_topic_descriptor_t* desc() { return &fsi_Loads_desc; }
  struct Scratch { std::vector<fsi_BodyLoads> l; };
  static C toC(const Loads& m, Scratch& s) {
    C c{};
    c.header = transport::toC(m.header);
    fillSeq(c.bodies, s.l, m.bodies);
    c.flow_rate = m.flowRate;
    c.pressure_drop = m.pressureDrop;
    c.long_operation_seconds = m.longOperationSeconds;
    c.rejected = cstr(m.rejected);
    return c;
  }
  static Loads fromC(const C& c) {
    return Loads{transport::fromC(c.header), readSeq<BodyLoads>(c.bodies), c.flow_rate, c.pressure_drop,
                 c.long_operation_seconds, c.rejected ? c.rejected : ""};
  }
};

template <> struct Traits<CheckpointReport> {
  using C = fsi_CheckpointReport;
  static const dds_topic_descriptor_t* desc() { return &fsi_CheckpointReport_desc; }
  struct Scratch {};
  static C toC(const CheckpointReport& m, Scratch&) {
    C c{};
    c.header = transport::toC(m.header);
    c.sender = static_cast<fsi_Participant>(m.sender);
    c.file = cstr(m.file);
    c.bytes = m.bytes;
    c.crc32 = m.crc;
    c.error = cstr(m.error);
    return c;
  }
  static CheckpointReport fromC(const C& c) {
    return CheckpointReport{transport::fromC(c.header), static_cast<Role>(c.sender), c.file ? c.file : "", c.bytes,
                            c.crc32, c.error ? c.error : ""};
  }
};

template <> struct Traits<Status> {
  using C = fsi_Status;
  static const dds_topic_descriptor_t* desc() { return &fsi_Status_desc; }
  struct Scratch {};
  static C toC(const Status& m, Scratch&) {
    C c{};
    c.sender = static_cast<fsi_Participant>(m.sender);
    c.run_id = cstr(m.runId);
    c.state = static_cast<fsi_State>(m.state);
    c.window = m.window;
    c.iteration = m.iteration;
    c.error = cstr(m.error);
    c.activity = cstr(m.activity);
    c.activity_seconds = m.activitySeconds;
    c.activity_elapsed = m.activityElapsed;
    return c;
  }
  static Status fromC(const C& c) {
    return Status{static_cast<Role>(c.sender), c.run_id ? c.run_id : "", static_cast<State>(c.state),
                  c.window, c.iteration, c.error ? c.error : "", c.activity ? c.activity : "",
                  c.activity_seconds, c.activity_elapsed};
  }
};

struct Participant::Impl {
  std::string runId;
  dds_entity_t participant = 0;
  dds_entity_t publisher = 0;
  dds_entity_t subscriber = 0;

  dds_entity_t topic(const dds_topic_descriptor_t* desc, const std::string& name) {
    return checkEntity(dds_create_topic(participant, desc, name.c_str(), nullptr, nullptr), "topic");
  }
};

Participant::Participant(const std::string& runId) : impl_(std::make_unique<Impl>()) {
  FSI_CHECK(!runId.empty(), "a run id is required");
  useLoopbackConfigUnlessSet();
  impl_->runId = runId;
  impl_->participant = checkEntity(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr),
                                   "participant (check CYCLONEDDS_URI and the loopback interface)");
  const std::string partition = "fsi/" + runId;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_partition1(qos, partition.c_str());
  impl_->publisher = dds_create_publisher(impl_->participant, qos, nullptr);
  impl_->subscriber = dds_create_subscriber(impl_->participant, qos, nullptr);
  dds_delete_qos(qos);
  if (impl_->publisher <= 0 || impl_->subscriber <= 0) {
    dds_delete(impl_->participant);
    throw Error("DDS: cannot create publisher/subscriber");
  }
}

Participant::~Participant() {
  if (impl_ && impl_->participant > 0) dds_delete(impl_->participant);
}

const std::string& Participant::runId() const { return impl_->runId; }

namespace detail {
struct WriterImpl {
  dds_entity_t writer = 0;
};
struct ReaderImpl {
  dds_entity_t reader = 0;
  dds_entity_t waitset = 0;
  dds_entity_t condition = 0;
};
} // namespace detail

static int depthFor(const std::string& topic) { return topic == topics::status ? 1 : 64; }

template <class T> Writer<T>::Writer(Participant& participant, const std::string& topic)
    : impl_(std::make_unique<detail::WriterImpl>()) {
  auto& p = participant.impl();
  const dds_entity_t t = p.topic(Traits<T>::desc(), topic);
  dds_qos_t* qos = dataQos(depthFor(topic), true);
  impl_->writer = dds_create_writer(p.publisher, t, qos, nullptr);
  dds_delete_qos(qos);
  checkEntity(impl_->writer, "writer");
}

template <class T> Writer<T>::~Writer() {
  if (impl_->writer > 0) dds_delete(impl_->writer);
}

template <class T> void Writer<T>::write(const T& sample) {
  typename Traits<T>::Scratch scratch;
  const auto c = Traits<T>::toC(sample, scratch);
  check(dds_write(impl_->writer, &c), "write");
}

template <class T> int Writer<T>::matchedReaders() const {
  dds_publication_matched_status_t st{};
  check(dds_get_publication_matched_status(impl_->writer, &st), "matched status");
  return static_cast<int>(st.current_count);
}

template <class T> Reader<T>::Reader(Participant& participant, const std::string& topic)
    : impl_(std::make_unique<detail::ReaderImpl>()) {
  auto& p = participant.impl();
  const dds_entity_t t = p.topic(Traits<T>::desc(), topic);
  dds_qos_t* qos = dataQos(depthFor(topic), false);
  impl_->reader = dds_create_reader(p.subscriber, t, qos, nullptr);
  dds_delete_qos(qos);
  checkEntity(impl_->reader, "reader");
  impl_->condition = checkEntity(dds_create_readcondition(impl_->reader, DDS_ANY_STATE), "read condition");
  impl_->waitset = checkEntity(dds_create_waitset(p.participant), "waitset");
  check(dds_waitset_attach(impl_->waitset, impl_->condition, 0), "waitset attach");
}

template <class T> Reader<T>::~Reader() {
  if (impl_->waitset > 0) dds_delete(impl_->waitset);
  if (impl_->reader > 0) dds_delete(impl_->reader);
}

template <class T> bool Reader<T>::take(T& out, std::chrono::microseconds timeout) {
  const dds_time_t deadline = dds_time() + std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count();
  for (;;) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info[1];
    const dds_return_t n = dds_take(impl_->reader, samples, info, 1, 1);
    check(n, "take");
    if (n > 0) {
      const bool valid = info[0].valid_data;
      if (valid) out = Traits<T>::fromC(*static_cast<const typename Traits<T>::C*>(samples[0]));
      dds_return_loan(impl_->reader, samples, n);
      if (valid) return true;
      continue;
    }
    const dds_time_t now = dds_time();
    if (now >= deadline) return false;
    const dds_return_t w = dds_waitset_wait_until(impl_->waitset, nullptr, 0, deadline);
    check(w, "wait");
  }
}

template class Writer<Command>;
template class Writer<Kinematics>;
template class Writer<Loads>;
template class Writer<Status>;
template class Writer<CheckpointReport>;
template class Reader<CheckpointReport>;
template class Reader<Command>;
template class Reader<Kinematics>;
template class Reader<Loads>;
template class Reader<Status>;

} // namespace fsi::transport
