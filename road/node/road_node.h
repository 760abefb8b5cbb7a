#pragma once
// The road process (`roadrig road`): publishes u and ud of the four wheels for every exchange
// step k = 0..N, running ahead of the plant as far as the reliable history lets it.

#include <functional>
#include <string>

#include "road/core/pit.h"
#include "runtime/lifecycle.h"
#include "runtime/producer.h"

namespace roadrig::road_node {

/// The road at time t.
using RoadProfile = std::function<road::WheelRoad(double t_s)>;

/// Runs the road role on `bus` (a process's Fast DDS bus, or an in-memory one in a test) with
/// `profile`. Exit codes: 0 done, 1 failed.
int RunRoad(runtime::Joined* bus, const node::NodeOptions& options, const node::ExchangeGrid& grid,
            const std::string& parameter_hash, const RoadProfile& profile);

/// The same on the buses of `join`, joining again as a process does (runtime::RunRejoiningRole).
int RunRoad(const runtime::BusJoiner& join, const node::NodeOptions& options,
            const node::ExchangeGrid& grid, const std::string& parameter_hash,
            const RoadProfile& profile);

/// What a road says it is (RunControl name, inputs_source): roadrig's own road gives its
/// scenario's profile; a program that gives another says so.
struct RoadIdentity {
  std::string name = "roadrig road";
  bool scenario_profile = true;  ///< its samples are its scenario's own road
};

/// The road role, made anew for each participant a process joins with
/// (runtime::RunRejoiningRole); the arguments must outlive the maker. A process runs it
/// with road/node/road_process.h.
runtime::RoleMaker RoadRoleMaker(const node::NodeOptions& options, const node::ExchangeGrid& grid,
                                 const std::string& parameter_hash, const RoadProfile& profile,
                                 const RoadIdentity& identity);

}  // namespace roadrig::road_node
