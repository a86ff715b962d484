#pragma once
// Events, manoeuvre episodes and key frames (MODEL.md §6), derived from the recorded instants.

#include "vochart/sim/result.hpp"

namespace vochart {

/// Fills result.events, result.manoeuvres, result.outcomes' CPA fields and result.keyframes
/// from result.instants (min distances must already be set by the simulator).
void derive_events(SimResult& result);

}  // namespace vochart
