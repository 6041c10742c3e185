#include "rcrs_protocol/urn.h"

namespace rcrs::urn {

std::string_view message_name(std::int32_t u) {
  switch (u) {
    case msg::kKgConnect:
      return "KGConnect";
    case msg::kKgAcknowledge:
      return "KGAcknowledge";
    case msg::kGkConnectOk:
      return "GKConnectOK";
    case msg::kGkConnectError:
      return "GKConnectError";
    case msg::kSkConnect:
      return "SKConnect";
    case msg::kSkAcknowledge:
      return "SKAcknowledge";
    case msg::kSkUpdate:
      return "SKUpdate";
    case msg::kKsConnectOk:
      return "KSConnectOK";
    case msg::kKsConnectError:
      return "KSConnectError";
    case msg::kKsUpdate:
      return "KSUpdate";
    case msg::kKsCommands:
      return "KSCommands";
    case msg::kKsAftershocksInfo:
      return "KSAftershocksInfo";
    case msg::kVkConnect:
      return "VKConnect";
    case msg::kVkAcknowledge:
      return "VKAcknowledge";
    case msg::kKvConnectOk:
      return "KVConnectOK";
    case msg::kKvConnectError:
      return "KVConnectError";
    case msg::kKvTimestep:
      return "KVTimestep";
    case msg::kAkConnect:
      return "AKConnect";
    case msg::kAkAcknowledge:
      return "AKAcknowledge";
    case msg::kKaConnectOk:
      return "KAConnectOK";
    case msg::kKaConnectError:
      return "KAConnectError";
    case msg::kKaSense:
      return "KASense";
    case msg::kShutdown:
      return "Shutdown";
    case msg::kEntityIdRequest:
      return "EntityIDRequest";
    case msg::kEntityIdResponse:
      return "EntityIDResponse";
    case cmd::kRest:
      return "AKRest";
    case cmd::kMove:
      return "AKMove";
    case cmd::kLoad:
      return "AKLoad";
    case cmd::kUnload:
      return "AKUnload";
    case cmd::kSay:
      return "AKSay";
    case cmd::kTell:
      return "AKTell";
    case cmd::kExtinguish:
      return "AKExtinguish";
    case cmd::kRescue:
      return "AKRescue";
    case cmd::kClear:
      return "AKClear";
    case cmd::kClearArea:
      return "AKClearArea";
    case cmd::kSubscribe:
      return "AKSubscribe";
    case cmd::kSpeak:
      return "AKSpeak";
    default:
      return "unknown";
  }
}

std::string_view component_name(std::int32_t u) {
  switch (u) {
    case comp::kRequestId:
      return "RequestID";
    case comp::kAgentId:
      return "AgentID";
    case comp::kVersion:
      return "Version";
    case comp::kName:
      return "Name";
    case comp::kRequestedEntityTypes:
      return "RequestedEntityTypes";
    case comp::kSimulatorId:
      return "SimulatorID";
    case comp::kRequestNumber:
      return "RequestNumber";
    case comp::kNumberOfIds:
      return "NumberOfIDs";
    case comp::kNewEntityIds:
      return "NewEntityIDs";
    case comp::kReason:
      return "Reason";
    case comp::kEntities:
      return "Entities";
    case comp::kViewerId:
      return "ViewerID";
    case comp::kAgentConfig:
      return "AgentConfig";
    case comp::kTime:
      return "Time";
    case comp::kUpdates:
      return "Updates";
    case comp::kHearing:
      return "Hearing";
    case comp::kIntensities:
      return "INTENSITIES";
    case comp::kTimes:
      return "TIMES";
    case comp::kId:
      return "ID";
    case comp::kCommands:
      return "Commands";
    case comp::kSimulatorConfig:
      return "SimulatorConfig";
    case comp::kChanges:
      return "Changes";
    case cmdcomp::kTarget:
      return "Target";
    case cmdcomp::kDestinationX:
      return "DestinationX";
    case cmdcomp::kDestinationY:
      return "DestinationY";
    case cmdcomp::kWater:
      return "Water";
    case cmdcomp::kPath:
      return "Path";
    case cmdcomp::kMessage:
      return "Message";
    case cmdcomp::kChannel:
      return "Channel";
    case cmdcomp::kChannels:
      return "Channels";
    default:
      return "unknown";
  }
}

std::string_view entity_name(std::int32_t u) {
  switch (u) {
    case entity::kWorld:
      return "World";
    case entity::kRoad:
      return "Road";
    case entity::kBlockade:
      return "Blockade";
    case entity::kBuilding:
      return "Building";
    case entity::kRefuge:
      return "Refuge";
    case entity::kHydrant:
      return "Hydrant";
    case entity::kGasStation:
      return "GasStation";
    case entity::kFireStation:
      return "FireStation";
    case entity::kAmbulanceCentre:
      return "AmbulanceCentre";
    case entity::kPoliceOffice:
      return "PoliceOffice";
    case entity::kCivilian:
      return "Civilian";
    case entity::kFireBrigade:
      return "FireBrigade";
    case entity::kAmbulanceTeam:
      return "AmbulanceTeam";
    case entity::kPoliceForce:
      return "PoliceForce";
    default:
      return "unknown";
  }
}

std::string_view property_name(std::int32_t u) {
  switch (u) {
    case prop::kStartTime:
      return "START_TIME";
    case prop::kLongitude:
      return "LONGITUDE";
    case prop::kLatitude:
      return "LATITUDE";
    case prop::kWindForce:
      return "WIND_FORCE";
    case prop::kWindDirection:
      return "WIND_DIRECTION";
    case prop::kX:
      return "X";
    case prop::kY:
      return "Y";
    case prop::kBlockades:
      return "BLOCKADES";
    case prop::kRepairCost:
      return "REPAIR_COST";
    case prop::kFloors:
      return "FLOORS";
    case prop::kBuildingAttributes:
      return "BUILDING_ATTRIBUTES";
    case prop::kIgnition:
      return "IGNITION";
    case prop::kFieryness:
      return "FIERYNESS";
    case prop::kBrokenness:
      return "BROKENNESS";
    case prop::kBuildingCode:
      return "BUILDING_CODE";
    case prop::kBuildingAreaGround:
      return "BUILDING_AREA_GROUND";
    case prop::kBuildingAreaTotal:
      return "BUILDING_AREA_TOTAL";
    case prop::kApexes:
      return "APEXES";
    case prop::kEdges:
      return "EDGES";
    case prop::kPosition:
      return "POSITION";
    case prop::kDirection:
      return "DIRECTION";
    case prop::kPositionHistory:
      return "POSITION_HISTORY";
    case prop::kStamina:
      return "STAMINA";
    case prop::kHp:
      return "HP";
    case prop::kDamage:
      return "DAMAGE";
    case prop::kBuriedness:
      return "BURIEDNESS";
    case prop::kTravelDistance:
      return "TRAVEL_DISTANCE";
    case prop::kWaterQuantity:
      return "WATER_QUANTITY";
    case prop::kTemperature:
      return "TEMPERATURE";
    case prop::kImportance:
      return "IMPORTANCE";
    case prop::kCapacity:
      return "CAPACITY";
    case prop::kBedCapacity:
      return "BED_CAPACITY";
    case prop::kOccupiedBeds:
      return "OCCUPIED_BEDS";
    case prop::kRefillCapacity:
      return "REFILL_CAPACITY";
    case prop::kWaitingListSize:
      return "WAITING_LIST_SIZE";
    default:
      return "unknown";
  }
}

}  // namespace rcrs::urn
