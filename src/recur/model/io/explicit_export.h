#pragma once
// PRISM's explicit file formats (.tra .sta .lab .srew .trew, and .obs for POMDPs), which
// `prism -importmodel base.tra,sta,lab` reads back.
#include <string>

#include "recur/model/model.h"

namespace recur::model::io {

/// Writes BASE.tra, BASE.sta, BASE.lab, BASE.srew/BASE.trew (per reward structure, numbered
/// when there are several) and BASE.obs (POMDPs), each atomically.
void export_model(const Model& m, const std::string& base);

std::string tra_text(const Model& m);
std::string sta_text(const Model& m);
std::string lab_text(const Model& m);

}  // namespace recur::model::io
