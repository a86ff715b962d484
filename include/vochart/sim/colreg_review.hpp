#pragma once
// COLREG analysis of a run, whatever the policy (docs/colreg.md): an EncounterTracker per
// target, then a compliance review of each encounter in the manner of Woerner et al.'s
// protocol evaluation — Rules 8, 13, 14, 15, 16 and 17, each with a pass/fail verdict, a score
// in [0, 1] and its evidence. simulate() runs it as the run is sailed; these are for a run
// recorded some other way. Pure: no I/O.

#include "vochart/sim/result.hpp"

namespace vochart {

/// Target i of run r at recorded instant k, as the classifier sees it.
EncounterObservation observe(const SimResult& r, std::size_t k, std::size_t i);

/// The analysis over the recorded instants, the ActionFor events marking where the own ship
/// starts to act for each target: fills result.colreg (episodes, held types and rule checks per
/// target) and adds the encounter events, keeping result.events sorted by time. An instant whose
/// decision assesses the targets must assess the instant's own positions and velocities: the
/// trackers take each target's range and CPA from that assessment.
void derive_colreg(SimResult& result);

}  // namespace vochart
