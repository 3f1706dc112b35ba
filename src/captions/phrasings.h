#pragma once
// How each fact value can be said, in the register of image-caption data
// (alt text, COCO-style descriptions): short lower-case noun phrases and
// clauses about what is visible, several per value so that a model learns
// the scene rather than one sentence (docs/captions.md, "Phrasings").
//
// Placeholders, filled by the caption writer: {a_obj} / {the_obj} (the
// fact's object with an article), {a_other} / {the_other} (its second
// object), {cm} (the measure in whole centimetres), {deg} (the measure in
// degrees, to the nearest 5).
#include <string>
#include <utility>
#include <vector>

namespace ig::captions {

// The phrasings of (kind, value); empty if the table has none.
const std::vector<std::string>& phrasings(const std::string& kind, const std::string& value);

// Every (kind, value) the table knows, for tests and docs.
std::vector<std::pair<std::string, std::string>> phrased_values();

}  // namespace ig::captions
