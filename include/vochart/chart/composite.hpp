#pragma once
// The composite figure: the key frames as a 2 × 2 panel (the paper's Fig. 4 and 5) with one
// shared legend, sized and scaled by a figure preset; runs with fewer key frames get fewer
// panels, never an empty one.

#include <span>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/style.hpp"

namespace vochart::chart {

/// Panels in reading order (two columns), a legend strip under them; with an odd number of
/// panels (three) the legend takes the free cell when it fits there, else the last panel is
/// centred, so that no cell is empty. Journal presets (fit_height) choose the page height from
/// the encounter's aspect; others keep the preset's.
DisplayList build_composite(const SimResult& result, std::span<const KeyFrame> frames,
                            const FigurePreset& preset, const KeyFrameOptions& options = {});

}  // namespace vochart::chart
