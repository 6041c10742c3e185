#include "rcrs_protocol/urn.h"

#include <algorithm>
#include <initializer_list>

namespace rcrs::urn {
namespace {

/// A URN and its human-readable name.
struct Named {
  std::int32_t urn;
  std::string_view name;
};

/// Every named URN of rcrs-protocol.md §3, in ascending order (the prefix is the family: urn >> 8).
constexpr Named kNames[] = {
    // messages
    {msg::kKgConnect, "KGConnect"},
    {msg::kKgAcknowledge, "KGAcknowledge"},
    {msg::kGkConnectOk, "GKConnectOK"},
    {msg::kGkConnectError, "GKConnectError"},
    {msg::kSkConnect, "SKConnect"},
    {msg::kSkAcknowledge, "SKAcknowledge"},
    {msg::kSkUpdate, "SKUpdate"},
    {msg::kKsConnectOk, "KSConnectOK"},
    {msg::kKsConnectError, "KSConnectError"},
    {msg::kKsUpdate, "KSUpdate"},
    {msg::kKsCommands, "KSCommands"},
    {msg::kKsAftershocksInfo, "KSAftershocksInfo"},
    {msg::kVkConnect, "VKConnect"},
    {msg::kVkAcknowledge, "VKAcknowledge"},
    {msg::kKvConnectOk, "KVConnectOK"},
    {msg::kKvConnectError, "KVConnectError"},
    {msg::kKvTimestep, "KVTimestep"},
    {msg::kAkConnect, "AKConnect"},
    {msg::kAkAcknowledge, "AKAcknowledge"},
    {msg::kKaConnectOk, "KAConnectOK"},
    {msg::kKaConnectError, "KAConnectError"},
    {msg::kKaSense, "KASense"},
    {msg::kShutdown, "Shutdown"},
    {msg::kEntityIdRequest, "EntityIDRequest"},
    {msg::kEntityIdResponse, "EntityIDResponse"},
    // control message components
    {comp::kRequestId, "RequestID"},
    {comp::kAgentId, "AgentID"},
    {comp::kVersion, "Version"},
    {comp::kName, "Name"},
    {comp::kRequestedEntityTypes, "RequestedEntityTypes"},
    {comp::kSimulatorId, "SimulatorID"},
    {comp::kRequestNumber, "RequestNumber"},
    {comp::kNumberOfIds, "NumberOfIDs"},
    {comp::kNewEntityIds, "NewEntityIDs"},
    {comp::kReason, "Reason"},
    {comp::kEntities, "Entities"},
    {comp::kViewerId, "ViewerID"},
    {comp::kAgentConfig, "AgentConfig"},
    {comp::kTime, "Time"},
    {comp::kUpdates, "Updates"},
    {comp::kHearing, "Hearing"},
    {comp::kIntensities, "INTENSITIES"},
    {comp::kTimes, "TIMES"},
    {comp::kId, "ID"},
    {comp::kCommands, "Commands"},
    {comp::kSimulatorConfig, "SimulatorConfig"},
    {comp::kChanges, "Changes"},
    // entity types
    {entity::kWorld, "World"},
    {entity::kRoad, "Road"},
    {entity::kBlockade, "Blockade"},
    {entity::kBuilding, "Building"},
    {entity::kRefuge, "Refuge"},
    {entity::kHydrant, "Hydrant"},
    {entity::kGasStation, "GasStation"},
    {entity::kFireStation, "FireStation"},
    {entity::kAmbulanceCentre, "AmbulanceCentre"},
    {entity::kPoliceOffice, "PoliceOffice"},
    {entity::kCivilian, "Civilian"},
    {entity::kFireBrigade, "FireBrigade"},
    {entity::kAmbulanceTeam, "AmbulanceTeam"},
    {entity::kPoliceForce, "PoliceForce"},
    // property types
    {prop::kStartTime, "START_TIME"},
    {prop::kLongitude, "LONGITUDE"},
    {prop::kLatitude, "LATITUDE"},
    {prop::kWindForce, "WIND_FORCE"},
    {prop::kWindDirection, "WIND_DIRECTION"},
    {prop::kX, "X"},
    {prop::kY, "Y"},
    {prop::kBlockades, "BLOCKADES"},
    {prop::kRepairCost, "REPAIR_COST"},
    {prop::kFloors, "FLOORS"},
    {prop::kBuildingAttributes, "BUILDING_ATTRIBUTES"},
    {prop::kIgnition, "IGNITION"},
    {prop::kFieryness, "FIERYNESS"},
    {prop::kBrokenness, "BROKENNESS"},
    {prop::kBuildingCode, "BUILDING_CODE"},
    {prop::kBuildingAreaGround, "BUILDING_AREA_GROUND"},
    {prop::kBuildingAreaTotal, "BUILDING_AREA_TOTAL"},
    {prop::kApexes, "APEXES"},
    {prop::kEdges, "EDGES"},
    {prop::kPosition, "POSITION"},
    {prop::kDirection, "DIRECTION"},
    {prop::kPositionHistory, "POSITION_HISTORY"},
    {prop::kStamina, "STAMINA"},
    {prop::kHp, "HP"},
    {prop::kDamage, "DAMAGE"},
    {prop::kBuriedness, "BURIEDNESS"},
    {prop::kTravelDistance, "TRAVEL_DISTANCE"},
    {prop::kWaterQuantity, "WATER_QUANTITY"},
    {prop::kTemperature, "TEMPERATURE"},
    {prop::kImportance, "IMPORTANCE"},
    {prop::kCapacity, "CAPACITY"},
    {prop::kBedCapacity, "BED_CAPACITY"},
    {prop::kOccupiedBeds, "OCCUPIED_BEDS"},
    {prop::kRefillCapacity, "REFILL_CAPACITY"},
    {prop::kWaitingListSize, "WAITING_LIST_SIZE"},
    // commands
    {cmd::kRest, "AKRest"},
    {cmd::kMove, "AKMove"},
    {cmd::kLoad, "AKLoad"},
    {cmd::kUnload, "AKUnload"},
    {cmd::kSay, "AKSay"},
    {cmd::kTell, "AKTell"},
    {cmd::kExtinguish, "AKExtinguish"},
    {cmd::kRescue, "AKRescue"},
    {cmd::kClear, "AKClear"},
    {cmd::kClearArea, "AKClearArea"},
    {cmd::kSubscribe, "AKSubscribe"},
    {cmd::kSpeak, "AKSpeak"},
    // command components
    {cmdcomp::kTarget, "Target"},
    {cmdcomp::kDestinationX, "DestinationX"},
    {cmdcomp::kDestinationY, "DestinationY"},
    {cmdcomp::kWater, "Water"},
    {cmdcomp::kPath, "Path"},
    {cmdcomp::kMessage, "Message"},
    {cmdcomp::kChannel, "Channel"},
    {cmdcomp::kChannels, "Channels"},
};

/// The name of `u` when its prefix is one of `families` (0x01 messages, 0x02 components, ...), else "unknown".
std::string_view name_in(std::int32_t u, std::initializer_list<std::int32_t> families) {
  if (std::find(families.begin(), families.end(), u >> 8) == families.end()) return "unknown";
  const auto* it =
      std::find_if(std::begin(kNames), std::end(kNames), [u](const Named& n) { return n.urn == u; });
  return it != std::end(kNames) ? it->name : "unknown";
}

}  // namespace

std::string_view message_name(std::int32_t u) {
  return name_in(u, {msg::kKgConnect >> 8, cmd::kRest >> 8});
}

std::string_view component_name(std::int32_t u) {
  return name_in(u, {comp::kRequestId >> 8, cmdcomp::kTarget >> 8});
}

std::string_view entity_name(std::int32_t u) {
  return name_in(u, {entity::kWorld >> 8});
}

std::string_view property_name(std::int32_t u) {
  return name_in(u, {prop::kStartTime >> 8});
}

}  // namespace rcrs::urn
