#pragma once
// The report's HTML sections that are not charts: tables and montages.
// Numbers a test compares against their source carry
// data-check="<kind>|<method or row>|<concept or column>|<field>".
#include <cstdint>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "report/grounding_results.h"
#include "report/key_frames.h"
#include "report/policy_results.h"

namespace ig::report {

std::string html_escape(const std::string& s);
std::string fixed(double v, int decimals, bool sign = false);

// Rows: each concept (then all concepts), one sub-row per method; columns:
// the ground-eval metrics. The best MAE of each concept is marked.
// data-check "g|<label>|<k or overall>|<metric field>".
std::string grounding_table_html(const GroundingResults& g, const ConceptSpec& spec);

// Per chosen trajectory a table: concepts down, ground truth then each
// method across, each cell the frame at that key with its index and error.
// data-check "key|<label>|<i>|<k>" on each index shown.
std::string montages_html(const GroundingResults& g, const ConceptSpec& spec, const std::vector<int64_t>& trajectories,
                          KeyFrames& frames);

// Rows arch + keys method, columns task / split, "mean ± spread (n seeds)".
// data-check "p|<row>|<column>|mean|spread|seeds" (percent for mean and spread).
std::string success_table_html(const std::vector<SuccessCell>& cells);

}  // namespace ig::report
