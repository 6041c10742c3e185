#pragma once
/// @file Entities and change sets from the protocol's generated protobuf messages (rcrs.proto), for code whose
/// own protobuf schema imports rcrs.proto (the replay's kernel log). The decoding is the message decoder's
/// (messages.h: properties, undefined values, defaults of a defined property with no slot set).
///
/// The generated classes are only declared here: a caller includes the generated `rcrs.pb.h` itself (the
/// `rcrs::rcrs_protocol_wire` target gives its include directory and the folder of rcrs.proto).

#include "rcrs_protocol/entity.h"

namespace rcrs::wire {
class EntityProto;
class ChangeSetProto;
}  // namespace rcrs::wire

namespace rcrs {

/// The entity of an EntityProto.
Entity decode_entity(const wire::EntityProto& p);
/// The change set of a ChangeSetProto.
ChangeSet decode_change_set(const wire::ChangeSetProto& p);

}  // namespace rcrs
