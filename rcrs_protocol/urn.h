#pragma once
/// @file URN constants of the RCRS 2.x protocol (rcrs-protocol.md §3): plain int32, prefix | n.

#include <cstdint>
#include <string_view>

namespace rcrs::urn {

/// Control messages (prefix 0x0100), rcrs-protocol.md §3.1.
namespace msg {
inline constexpr std::int32_t kKgConnect = 257;       ///< GIS connect (not for agents).
inline constexpr std::int32_t kKgAcknowledge = 258;   ///< GIS acknowledge.
inline constexpr std::int32_t kGkConnectOk = 259;     ///< GIS connect ok.
inline constexpr std::int32_t kGkConnectError = 260;  ///< GIS connect error.
inline constexpr std::int32_t kSkConnect = 261;       ///< Simulator connect.
inline constexpr std::int32_t kSkAcknowledge = 262;   ///< Simulator acknowledge.
inline constexpr std::int32_t kSkUpdate = 263;        ///< Simulator update.
inline constexpr std::int32_t kKsConnectOk = 264;     ///< Kernel → simulator connect ok.
inline constexpr std::int32_t kKsConnectError = 265;  ///< Kernel → simulator connect error.
inline constexpr std::int32_t kKsUpdate = 266;        ///< Kernel → simulator update.
inline constexpr std::int32_t kKsCommands = 267;      ///< Kernel → simulator commands.
inline constexpr std::int32_t kKsAftershocksInfo = 268;  ///< Aftershocks info.
inline constexpr std::int32_t kVkConnect = 269;       ///< Viewer connect.
inline constexpr std::int32_t kVkAcknowledge = 270;   ///< Viewer acknowledge.
inline constexpr std::int32_t kKvConnectOk = 271;     ///< Kernel → viewer connect ok.
inline constexpr std::int32_t kKvConnectError = 272;  ///< Kernel → viewer connect error.
inline constexpr std::int32_t kKvTimestep = 273;      ///< Kernel → viewer timestep.
inline constexpr std::int32_t kAkConnect = 274;       ///< Agent → kernel: connect request.
inline constexpr std::int32_t kAkAcknowledge = 275;   ///< Agent → kernel: acknowledge.
inline constexpr std::int32_t kKaConnectOk = 276;     ///< Kernel → agent: connect accepted.
inline constexpr std::int32_t kKaConnectError = 277;  ///< Kernel → agent: connect refused.
inline constexpr std::int32_t kKaSense = 278;         ///< Kernel → agent: perception of one step.
inline constexpr std::int32_t kShutdown = 279;        ///< Kernel → agent: end of run.
inline constexpr std::int32_t kEntityIdRequest = 280;   ///< Simulators only.
inline constexpr std::int32_t kEntityIdResponse = 281;  ///< Simulators only.
}  // namespace msg

/// Control message components (prefix 0x0200), rcrs-protocol.md §3.2.
namespace comp {
inline constexpr std::int32_t kRequestId = 513;            ///< RequestID.
inline constexpr std::int32_t kAgentId = 514;              ///< AgentID.
inline constexpr std::int32_t kVersion = 515;              ///< Version.
inline constexpr std::int32_t kName = 516;                 ///< Name.
inline constexpr std::int32_t kRequestedEntityTypes = 517; ///< RequestedEntityTypes.
inline constexpr std::int32_t kSimulatorId = 518;          ///< SimulatorID.
inline constexpr std::int32_t kRequestNumber = 519;        ///< RequestNumber.
inline constexpr std::int32_t kNumberOfIds = 520;          ///< NumberOfIDs.
inline constexpr std::int32_t kNewEntityIds = 521;         ///< NewEntityIDs.
inline constexpr std::int32_t kReason = 522;               ///< Reason.
inline constexpr std::int32_t kEntities = 523;             ///< Entities.
inline constexpr std::int32_t kViewerId = 524;             ///< ViewerID.
inline constexpr std::int32_t kAgentConfig = 525;          ///< AgentConfig.
inline constexpr std::int32_t kTime = 526;                 ///< Time.
inline constexpr std::int32_t kUpdates = 527;              ///< Updates.
inline constexpr std::int32_t kHearing = 528;              ///< Hearing.
inline constexpr std::int32_t kIntensities = 529;          ///< INTENSITIES.
inline constexpr std::int32_t kTimes = 530;                ///< TIMES.
inline constexpr std::int32_t kId = 531;                   ///< ID.
inline constexpr std::int32_t kCommands = 532;             ///< Commands.
inline constexpr std::int32_t kSimulatorConfig = 533;      ///< SimulatorConfig.
inline constexpr std::int32_t kChanges = 534;              ///< Changes.
}  // namespace comp

/// Entity types (prefix 0x1100), rcrs-protocol.md §3.3.
namespace entity {
inline constexpr std::int32_t kWorld = 4353;            ///< World (never sent to agents).
inline constexpr std::int32_t kRoad = 4354;             ///< Road (an Area).
inline constexpr std::int32_t kBlockade = 4355;         ///< Blockade.
inline constexpr std::int32_t kBuilding = 4356;         ///< Building (an Area).
inline constexpr std::int32_t kRefuge = 4357;           ///< Refuge (Building subtype).
inline constexpr std::int32_t kHydrant = 4358;          ///< Hydrant (Road subtype).
inline constexpr std::int32_t kGasStation = 4359;       ///< Gas station (Building subtype).
inline constexpr std::int32_t kFireStation = 4360;      ///< Fire station (Building subtype, centre agent).
inline constexpr std::int32_t kAmbulanceCentre = 4361;  ///< Ambulance centre (Building subtype, centre agent).
inline constexpr std::int32_t kPoliceOffice = 4362;     ///< Police office (Building subtype, centre agent).
inline constexpr std::int32_t kCivilian = 4363;         ///< Civilian (Human).
inline constexpr std::int32_t kFireBrigade = 4364;      ///< Fire brigade (Human, platoon agent).
inline constexpr std::int32_t kAmbulanceTeam = 4365;    ///< Ambulance team (Human, platoon agent).
inline constexpr std::int32_t kPoliceForce = 4366;      ///< Police force (Human, platoon agent).
}  // namespace entity

/// Property types (prefix 0x1200), rcrs-protocol.md §3.4.
namespace prop {
inline constexpr std::int32_t kStartTime = 4609;           ///< START_TIME (int).
inline constexpr std::int32_t kLongitude = 4610;           ///< LONGITUDE (int).
inline constexpr std::int32_t kLatitude = 4611;            ///< LATITUDE (int).
inline constexpr std::int32_t kWindForce = 4612;           ///< WIND_FORCE (int).
inline constexpr std::int32_t kWindDirection = 4613;       ///< WIND_DIRECTION (int).
inline constexpr std::int32_t kX = 4614;                   ///< X (int, mm).
inline constexpr std::int32_t kY = 4615;                   ///< Y (int, mm).
inline constexpr std::int32_t kBlockades = 4616;           ///< BLOCKADES (list of entity ids).
inline constexpr std::int32_t kRepairCost = 4617;          ///< REPAIR_COST (int).
inline constexpr std::int32_t kFloors = 4618;              ///< FLOORS (int).
inline constexpr std::int32_t kBuildingAttributes = 4619;  ///< BUILDING_ATTRIBUTES (int).
inline constexpr std::int32_t kIgnition = 4620;            ///< IGNITION (bool).
inline constexpr std::int32_t kFieryness = 4621;           ///< FIERYNESS (int 0..8).
inline constexpr std::int32_t kBrokenness = 4622;          ///< BROKENNESS (int).
inline constexpr std::int32_t kBuildingCode = 4623;        ///< BUILDING_CODE (0 wood, 1 steel, 2 concrete).
inline constexpr std::int32_t kBuildingAreaGround = 4624;  ///< BUILDING_AREA_GROUND (int, m²).
inline constexpr std::int32_t kBuildingAreaTotal = 4625;   ///< BUILDING_AREA_TOTAL (int, m²).
inline constexpr std::int32_t kApexes = 4626;              ///< APEXES (int list x0,y0,x1,y1,…).
inline constexpr std::int32_t kEdges = 4627;               ///< EDGES (edge list).
inline constexpr std::int32_t kPosition = 4628;            ///< POSITION (entity id).
inline constexpr std::int32_t kDirection = 4629;           ///< DIRECTION (int).
inline constexpr std::int32_t kPositionHistory = 4630;     ///< POSITION_HISTORY (int list).
inline constexpr std::int32_t kStamina = 4631;             ///< STAMINA (int).
inline constexpr std::int32_t kHp = 4632;                  ///< HP (int).
inline constexpr std::int32_t kDamage = 4633;              ///< DAMAGE (int).
inline constexpr std::int32_t kBuriedness = 4634;          ///< BURIEDNESS (int).
inline constexpr std::int32_t kTravelDistance = 4635;      ///< TRAVEL_DISTANCE (int).
inline constexpr std::int32_t kWaterQuantity = 4636;       ///< WATER_QUANTITY (int).
inline constexpr std::int32_t kTemperature = 4637;         ///< TEMPERATURE (int).
inline constexpr std::int32_t kImportance = 4638;          ///< IMPORTANCE (int).
inline constexpr std::int32_t kCapacity = 4639;            ///< CAPACITY (int).
inline constexpr std::int32_t kBedCapacity = 4640;         ///< BED_CAPACITY (int).
inline constexpr std::int32_t kOccupiedBeds = 4641;        ///< OCCUPIED_BEDS (int).
inline constexpr std::int32_t kRefillCapacity = 4642;      ///< REFILL_CAPACITY (int).
inline constexpr std::int32_t kWaitingListSize = 4643;     ///< WAITING_LIST_SIZE (int).
}  // namespace prop

/// Standard commands (prefix 0x1300), rcrs-protocol.md §3.5.
namespace cmd {
inline constexpr std::int32_t kRest = 4865;        ///< AK_REST.
inline constexpr std::int32_t kMove = 4866;        ///< AK_MOVE.
inline constexpr std::int32_t kLoad = 4867;        ///< AK_LOAD.
inline constexpr std::int32_t kUnload = 4868;      ///< AK_UNLOAD.
inline constexpr std::int32_t kSay = 4869;         ///< AK_SAY.
inline constexpr std::int32_t kTell = 4870;        ///< AK_TELL.
inline constexpr std::int32_t kExtinguish = 4871;  ///< AK_EXTINGUISH.
inline constexpr std::int32_t kRescue = 4872;      ///< AK_RESCUE.
inline constexpr std::int32_t kClear = 4873;       ///< AK_CLEAR.
inline constexpr std::int32_t kClearArea = 4874;   ///< AK_CLEAR_AREA.
inline constexpr std::int32_t kSubscribe = 4875;   ///< AK_SUBSCRIBE.
inline constexpr std::int32_t kSpeak = 4876;       ///< AK_SPEAK.
}  // namespace cmd

/// Command components (prefix 0x1400), rcrs-protocol.md §3.6.
namespace cmdcomp {
inline constexpr std::int32_t kTarget = 5121;        ///< Target.
inline constexpr std::int32_t kDestinationX = 5122;  ///< DestinationX.
inline constexpr std::int32_t kDestinationY = 5123;  ///< DestinationY.
inline constexpr std::int32_t kWater = 5124;         ///< Water.
inline constexpr std::int32_t kPath = 5125;          ///< Path.
inline constexpr std::int32_t kMessage = 5126;       ///< Message.
inline constexpr std::int32_t kChannel = 5127;       ///< Channel.
inline constexpr std::int32_t kChannels = 5128;      ///< Channels.
}  // namespace cmdcomp

/// True for the building family (Building, Refuge, GasStation, FireStation, AmbulanceCentre, PoliceOffice).
constexpr bool is_building_type(std::int32_t t) {
  return t == entity::kBuilding || (t >= entity::kRefuge && t <= entity::kPoliceOffice && t != entity::kHydrant);
}
/// True for the area family (Road, Hydrant and the building family).
constexpr bool is_area_type(std::int32_t t) {
  return t == entity::kRoad || t == entity::kHydrant || is_building_type(t);
}
/// True for humans (Civilian, FireBrigade, AmbulanceTeam, PoliceForce).
constexpr bool is_human_type(std::int32_t t) { return t >= entity::kCivilian && t <= entity::kPoliceForce; }
/// True for every entity type of §3.3.
constexpr bool is_known_entity_type(std::int32_t t) { return t >= entity::kWorld && t <= entity::kPoliceForce; }

/// Human-readable name of a message or command URN ("AKMove"), or "URN(<n>)" style "unknown" for others.
std::string_view message_name(std::int32_t urn);
/// Human-readable name of a component URN ("AgentID", "Path"), or "unknown".
std::string_view component_name(std::int32_t urn);
/// Human-readable name of an entity URN ("Building"), or "unknown".
std::string_view entity_name(std::int32_t urn);
/// Human-readable name of a property URN ("FIERYNESS"), or "unknown".
std::string_view property_name(std::int32_t urn);

}  // namespace rcrs::urn
