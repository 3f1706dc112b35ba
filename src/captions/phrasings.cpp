#include "captions/phrasings.h"

#include <map>

namespace ig::captions {

namespace {

using Table = std::map<std::pair<std::string, std::string>, std::vector<std::string>>;

// Kept clear of the bundled concepts' sentences (concepts/*.json): a test
// checks that no caption equals or contains one of them.
const Table& table() {
  static const Table t = {
      // The scene itself, as most photos of a robot cell are captioned.
      {{"scene", "table"},
       {"a white robot arm at a checkered table", "a robot arm over a brown tabletop", "a tabletop robot workspace",
        "a robotic arm working on a table"}},
      {{"scene", "box"},
       {"a tan box with a square hole in its side", "a robot arm beside a box with a hole",
        "a tan box with a hole in one side"}},
      {{"scene", "faucet"},
       {"a silver faucet with {a_obj} on a table", "a robot arm beside a tabletop faucet",
        "a metal tap with {a_obj}"}},

      {{"gripper", "open"},
       {"an open robot gripper", "the gripper is open", "a robot hand with its fingers spread",
        "gripper fingers wide apart"}},
      {{"gripper", "closed"},
       {"a closed robot gripper", "the gripper is closed", "a robot hand with its fingers shut",
        "gripper fingers drawn in"}},

      {{"relation", "holding"},
       {"a robot gripper holding {a_obj}", "{a_obj} in the robot's hand", "{a_obj} held between two fingers",
        "robot fingers wrapped around {a_obj}"}},
      {{"relation", "touching"},
       {"robot fingers touching {the_obj}", "the gripper pushing against {the_obj}",
        "{a_obj} in contact with the robot hand"}},
      {{"relation", "around"},
       {"the gripper down around {the_obj}", "{a_obj} between the robot's fingers", "a robot hand right at {the_obj}"}},
      {{"relation", "above"},
       {"a robot gripper above {a_obj}", "the gripper over {the_obj}", "{a_obj} below the robot hand"}},
      {{"relation", "near"},
       {"a robot gripper close to {a_obj}", "the gripper next to {the_obj}", "{a_obj} right by the robot hand"}},
      {{"relation", "away"},
       {"the gripper away from {the_obj}", "a robot hand far from {the_obj}", "{a_obj} some distance from the gripper"}},

      {{"height", "on_table"},
       {"{a_obj} resting on the table", "{a_obj} on a brown checkered table", "{the_obj} is on the tabletop"}},
      {{"height", "low"},
       {"{a_obj} just off the table", "{the_obj} a little above the table", "{a_obj} raised {cm} cm off the table"}},
      {{"height", "lifted"},
       {"{a_obj} lifted off the table", "{the_obj} up above the tabletop", "{a_obj} about {cm} cm above the table"}},
      {{"height", "high"},
       {"{a_obj} high above the table", "{the_obj} raised well above the tabletop",
        "{a_obj} about {cm} cm over the table"}},

      {{"goal", "at"},
       {"{a_obj} at {the_other}", "{the_obj} inside {the_other}", "{a_other} around {the_obj}"}},
      {{"goal", "near"},
       {"{a_obj} close to {a_other}", "{the_obj} next to {the_other}", "{a_other} near {the_obj}"}},
      {{"goal", "away"},
       {"{a_other} floating apart from {the_obj}", "{the_obj} far from {the_other}", "{a_other} some way off"}},

      {{"stack", "apart"},
       {"{a_obj} apart from {a_other}", "{the_obj} and {the_other} not stacked", "{a_other} away from {the_obj}"}},
      {{"stack", "over"},
       {"{a_obj} right over {a_other}", "{the_obj} directly above {the_other}", "{a_other} under {the_obj}"}},
      {{"stack", "on"},
       {"{a_obj} stacked on {a_other}", "{the_obj} on top of {the_other}", "{a_other} with {a_obj} on it"}},

      {{"peg_hole", "far"},
       {"{the_obj} far from {the_other}", "{the_other} well away from {the_obj}", "{the_obj} a long way from {the_other}"}},
      {{"peg_hole", "near"},
       {"{the_obj} close to {the_other}", "{the_obj} near {the_other}", "{the_other} just ahead of {the_obj}"}},
      {{"peg_hole", "aligned"},
       {"{the_obj} in line with {the_other}", "{the_obj} pointing straight at {the_other}",
        "{the_obj} on the axis of {the_other}"}},
      {{"peg_hole", "partly_inserted"},
       {"{the_obj} entering {the_other}", "the tip of {the_obj} in {the_other}", "{the_obj} a little way into {the_other}"}},
      {{"peg_hole", "half_inserted"},
       {"{the_obj} pushed deep into {the_other}", "{the_obj} far into {the_other}",
        "{the_obj} sunk {cm} cm into {the_other}"}},

      {{"handle_turn", "not_turned"},
       {"{the_obj} in its starting position", "{the_obj} not turned yet", "{the_obj} unmoved"}},
      {{"handle_turn", "slightly"},
       {"{the_obj} turned a little", "{the_obj} rotated slightly", "{the_obj} turned about {deg} degrees"}},
      {{"handle_turn", "partly"},
       {"{the_obj} turned partway round", "{the_obj} about halfway round", "{the_obj} rotated about {deg} degrees"}},
      {{"handle_turn", "mostly"},
       {"{the_obj} turned most of the way", "{the_obj} nearly all the way round",
        "{the_obj} rotated about {deg} degrees"}},
      {{"handle_turn", "fully"},
       {"{the_obj} turned all the way", "{the_obj} fully rotated", "{the_obj} swung round about {deg} degrees"}},
  };
  return t;
}

}  // namespace

const std::vector<std::string>& phrasings(const std::string& kind, const std::string& value) {
  static const std::vector<std::string> none;
  const auto it = table().find({kind, value});
  return it == table().end() ? none : it->second;
}

std::vector<std::pair<std::string, std::string>> phrased_values() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& [k, _] : table()) v.push_back(k);
  return v;
}

}  // namespace ig::captions
