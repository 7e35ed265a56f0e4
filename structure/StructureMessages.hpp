#pragma once
/// \file StructureMessages.hpp
/// Conversions between a StructureModel and the coupling messages.

#include "common/transport/Messages.hpp"
#include "structure/StructureModel.hpp"

#include <vector>

namespace fsi::structure {

/// Kinematics of every body of `model`, in the model's body order.
transport::Kinematics kinematicsMessage(const StructureModel& model);

/// Total external moment on each body in the model's order [N m], from loads named by body.
/// No loads at all (the first window of a run) means no moment. Throws fsi::Error when a body is missing.
std::vector<double> momentsFromLoads(const StructureModel& model, const std::vector<transport::BodyLoads>& loads);

} // namespace fsi::structure
