#pragma once
// The report's HTML sections that are not charts: tables and montages.
// Numbers a test compares against their source carry
// data-check="<kind>|<method or row>|<concept or column>|<field>".
#include <cstdint>
#include <string>
#include <vector>

#include "concepts/concept_spec.h"
#include "eval/success_table.h"
#include "report/grounding_results.h"
#include "report/key_frames.h"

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

// The paper's success tables (eval/success_table.h, the numbers of
// `policy table --json`), one HTML table each, a cell "mean ± spread (n N)" ("mean (n 1)" for one run)
// in success %. As `policy table` prints them: tables no result reached are
// left out, and so are columns no result reached.
// data-check "p|<table number>|<method>|<column>|<mean, spread or n>".
std::string success_tables_html(const std::vector<eval::SuccessTable>& tables);

}  // namespace ig::report
