#!/usr/bin/python3
"""Writes concepts/reference/<Task>.json: concept specs whose concepts are
CoTPC's own hand-written key states (../shared/docs/policy.md, "Key states";
src/ground/baselines/baseline_manual_rules.cpp), K 2 or 3 where our bundled
specs have 5:

  PickCube          first grasp, final                      (K 2)
  StackCube         first grasp of A, A on B at release, final (K 3)
  PegInsertionSide  first grasp, first pre-inserted, final  (K 3)
  TurnFaucet        first contact with the handle, final    (K 2)

With them `ground --method manual-rules` gives exactly the reference's key
states (one rule per concept, none repeated to fill 5 slots), and a CoTPC
trained on those keys is the reference's CoTPC; `policy table` names its
row `CoTPC (manual-rules, K 2)`. `--method oracle` gives the same frames
except StackCube's second (its event is the first obs with A on B, the
rule's is the release). Texts and paraphrases are the bundled spec's for
the same moment; the final state of StackCube, which no bundled concept
describes, has its own.

Run from the repository root:  /usr/bin/python3 scripts/make_reference_concepts.py
"""
import json
import os

# (bundled concept index, or a concept of its own; the event to use)
RELEASED_ON_GREEN = {
    "description": "Red cube released, resting on top of the green cube.",
    "paraphrases": [
        "The red cube sits on the green cube, no longer held.",
        "Red block left stacked on the green block.",
        "The gripper has let go of the red cube atop the green cube.",
        "Red cube stacked on the green one, fingers open.",
        "The red cube stays on the green cube by itself.",
        "Released red cube resting on the green cube.",
        "Red block set down on the green block and let go.",
        "The two cubes are stacked and the gripper is free.",
        "Red cube placed on the green cube, the arm moving away.",
        "The robot has released the red cube on top of the green cube.",
    ],
}
RULES = {
    "PickCube": [(2, "first:is_grasped"), (4, "final")],
    "StackCube": [(2, "first:is_cubeA_grasped"), (4, "first:is_cubeA_on_cubeB"), (RELEASED_ON_GREEN, "final")],
    "PegInsertionSide": [(2, "first:is_grasped"), (3, "first:pre_inserted"), (4, "final")],
    "TurnFaucet": [(2, "first:is_contacted"), (4, "final")],
}


def reference_spec(task, bundled):
    concepts = []
    for source, event in RULES[task]:
        c = dict(bundled["concepts"][source]) if isinstance(source, int) else dict(source)
        c["event"] = event
        # every event here is a flag or the end: it applies to outside demos too
        c["outside_event"] = event
        concepts.append(c)
    spec = dict(bundled, concepts=concepts)
    spec["source"] = {
        "kind": "reference-rules",
        "note": "CoTPC's hand-written key states (K %d), texts from concepts/%s.json; "
        "written by scripts/make_reference_concepts.py" % (len(concepts), task),
    }
    return spec


def main():
    os.makedirs("concepts/reference", exist_ok=True)
    for task in RULES:
        with open("concepts/%s.json" % task) as f:
            bundled = json.load(f)
        path = "concepts/reference/%s.json" % task
        with open(path + ".tmp", "w") as f:
            json.dump(reference_spec(task, bundled), f, indent=2, ensure_ascii=False)
            f.write("\n")
        os.replace(path + ".tmp", path)
        print("wrote", path)


if __name__ == "__main__":
    main()
