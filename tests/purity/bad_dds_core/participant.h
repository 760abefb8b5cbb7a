#pragma once
// A fixture for purity.check_refuses_fast_dds: a "core" header that talks DDS.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <string>

inline std::string ParticipantName() { return "core"; }
