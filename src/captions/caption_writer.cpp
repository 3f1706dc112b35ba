#include "captions/caption_writer.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "captions/phrasings.h"
#include "core/seeded_random.h"

namespace ig::captions {

namespace {

constexpr double kPi = 3.14159265358979323846;

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

const std::string& name_of(const std::map<std::string, std::string>& names, const std::string& id, const Fact& f) {
  const auto it = names.find(id);
  if (it == names.end()) throw std::logic_error("caption writer: fact " + f.key() + " names unknown object '" + id + "'");
  return it->second;
}

std::string phrase(const Fact& f, const std::string& pattern, const std::map<std::string, std::string>& names) {
  std::string s = pattern;
  if (s.find("_obj}") != std::string::npos) {
    const std::string& n = name_of(names, f.object, f);
    replace_all(s, "{a_obj}", with_indefinite_article(n));
    replace_all(s, "{the_obj}", "the " + n);
  }
  if (s.find("_other}") != std::string::npos) {
    const std::string& n = name_of(names, f.other, f);
    replace_all(s, "{a_other}", with_indefinite_article(n));
    replace_all(s, "{the_other}", "the " + n);
  }
  replace_all(s, "{cm}", std::to_string(std::lround(f.measure * 100)));
  replace_all(s, "{deg}", std::to_string(5 * std::lround(f.measure * 180 / kPi / 5)));
  return s;
}

}  // namespace

std::mt19937_64 caption_rng(uint64_t seed, int64_t episode_id, int64_t frame) {
  const auto e = static_cast<uint64_t>(episode_id), t = static_cast<uint64_t>(frame);
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(e),
                    static_cast<uint32_t>(e >> 32), static_cast<uint32_t>(t), static_cast<uint32_t>(t >> 32)};
  return std::mt19937_64(seq);
}

std::string write_caption(std::vector<Fact> facts, const SceneObjects& objects, std::mt19937_64& rng) {
  // One name per object for the whole caption (map order: deterministic).
  std::map<std::string, std::string> names;
  for (const auto& [id, o] : objects) names[id] = o.names.at(uniform_below(rng, o.names.size()));
  seeded_shuffle(facts, rng);
  std::string caption;
  for (size_t i = 0; i < facts.size(); ++i) {
    const auto& options = phrasings(facts[i].kind, facts[i].value);
    if (options.empty())
      throw std::logic_error("caption writer: no phrasings for " + facts[i].key() + " = " + facts[i].value);
    const std::string p = phrase(facts[i], options[uniform_below(rng, options.size())], names);
    if (i == 0) caption = p;
    else caption += (i + 1 == facts.size() && uniform_below(rng, 2) ? " and " : ", ") + p;
  }
  return caption;
}

}  // namespace ig::captions
