// Internal: calls a generic function with the plain message type of a
// MessageType, so that each vendor writes its typed entities once, and makes
// them for every vendor alike.
#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mpcg/dds/messages.hpp"
#include "mpcg/dds/participant.hpp"
#include "mpcg/dds/topics.hpp"

namespace mpcg::dds::detail {

template <class T>
struct TypeTag {
  using type = T;
};

template <class F>
auto visit_message_type(MessageType type, F&& f) {
  switch (type) {
#define MPCG_DDS_VISIT_CASE(Struct, Enumerator, topic) \
  case MessageType::Enumerator:                        \
    return f(TypeTag<msg::Struct>{});
    MPCG_DDS_ALL_MESSAGE_TYPES(MPCG_DDS_VISIT_CASE)
#undef MPCG_DDS_VISIT_CASE
  }
  // Only a value outside the enumerators gets here.
  return f(TypeTag<msg::Status>{});
}

/// What every vendor's participant does alike: make its typed writer or
/// reader, VendorWriter<Msg> or VendorReader<Msg>, for the plain type of a
/// MessageType. Self is the vendor's participant, which the entities keep
/// alive; each is constructed from (std::shared_ptr<Self>, topic, QoS).
template <class Self, template <class> class VendorWriter, template <class> class VendorReader>
class TypedParticipant : public Participant {
 public:
  using Participant::Participant;

 protected:
  std::unique_ptr<WriterBackend> make_writer(MessageType type, const std::string& topic,
                                             const QosProfile& qos) override {
    return make_entity<WriterBackend, VendorWriter>(type, topic, qos);
  }
  std::unique_ptr<ReaderBackend> make_reader(MessageType type, const std::string& topic,
                                             const QosProfile& qos) override {
    return make_entity<ReaderBackend, VendorReader>(type, topic, qos);
  }

 private:
  template <class Base, template <class> class Entity>
  std::unique_ptr<Base> make_entity(MessageType type, const std::string& topic,
                                    const QosProfile& qos) {
    auto self = std::static_pointer_cast<Self>(shared_from_this());
    return visit_message_type(type, [&](auto tag) -> std::unique_ptr<Base> {
      using Msg = typename decltype(tag)::type;
      return std::make_unique<Entity<Msg>>(self, topic, qos);
    });
  }
};

/// A participant's topics by name. A name is one topic of one type, the
/// same for every vendor; `Handle` is the vendor's topic.
template <class Handle>
class TopicTable {
 public:
  /// The topic `name`, made by `create()` (under the table's lock) the first
  /// time; throws DdsError if it exists with another type.
  template <class Create>
  Handle find_or_create(const std::string& name, MessageType type, Create&& create) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = topics_.find(name);
    if (it != topics_.end()) {
      if (it->second.type != type) {
        throw DdsError("topic '" + name + "' exists with type " + type_name(it->second.type) +
                       ", not " + type_name(type));
      }
      return it->second.handle;
    }
    const Handle handle = create();
    topics_[name] = Entry{type, handle};
    return handle;
  }

  /// Forgets every topic (their participant was deleted with them).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    topics_.clear();
  }

 private:
  struct Entry {
    MessageType type;
    Handle handle;
  };
  std::mutex mutex_;
  std::map<std::string, Entry> topics_;
};

/// " in partition 'a', 'b'" for an error message; "" for the default one.
inline std::string where(const std::vector<std::string>& partitions) {
  if (partitions.empty()) return "";
  std::string out = partitions.size() == 1 ? " in partition " : " in partitions ";
  for (std::size_t i = 0; i < partitions.size(); ++i) {
    out += (i > 0 ? ", '" : "'") + partitions[i] + "'";
  }
  return out;
}
inline std::string where(const QosProfile& qos) {
  return where(qos.partitions);
}

/// A participant's publishers (or subscribers), one per partition set:
/// partition is a Publisher/Subscriber policy in DDS. Made on first use,
/// kept until the participant goes (a handful: a process serves few sets).
template <class Handle>
class PartitionTable {
 public:
  /// The entity of `partitions` (in any order), made by `create(sorted)`
  /// under the table's lock the first time.
  template <class Create>
  Handle find_or_create(std::vector<std::string> partitions, Create&& create) {
    std::sort(partitions.begin(), partitions.end());
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = entities_.find(partitions);
    if (it != entities_.end()) return it->second;
    const Handle handle = create(partitions);
    entities_.emplace(std::move(partitions), handle);
    return handle;
  }
  /// Forgets every entity (their participant deleted them).
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    entities_.clear();
  }

 private:
  std::mutex mutex_;
  std::map<std::vector<std::string>, Handle> entities_;
};

/// Equality of two C strings at compile time (for the static_asserts that tie
/// the generated code to messages.hpp and topics.hpp).
constexpr bool same_text(const char* a, const char* b) {
  for (; *a != '\0' || *b != '\0'; ++a, ++b) {
    if (*a != *b) return false;
  }
  return true;
}

}  // namespace mpcg::dds::detail
