// The case study's buildings, transcribed from ../shared/case-study (header comments of
// the PRISM files give the layouts).
#include "recur/scenario/exact/example_problems.h"

#include <string>

namespace recur::scenario {

namespace {

void block(PlanProblem& p, const std::string& room, int from, int to) {
  for (PlanRoom& r : p.rooms)
    if (p.places[r.place].name == room)
      for (int t = from; t < to; ++t) r.blocked_steps.push_back(t);
}

// Rooms R1..R4 are in use at the same steps in both buildings of the case study.
void block_case_study_timetable(PlanProblem& p) {
  block(p, "R1", 8, 10);
  block(p, "R2", 12, 14);
  block(p, "R3", 10, 12);
  block(p, "R4", 15, 16);
}

}  // namespace

PlanProblem reduced_building(int charge_rate) {
  PlanProblem p;
  p.name = "reduced-cr" + std::to_string(charge_rate);
  p.period = 24;
  p.add_place("C1", true);
  for (const char* r : {"R1", "R2", "R3", "R4"}) p.add_room(r, 1, 12);
  for (const char* r : {"R1", "R2", "R3", "R4"})
    if (std::string(r) != "R1") p.add_door("R1", r);
  p.add_door("C1", "R1");
  p.add_robot("B1", "C1", 6, charge_rate, 1, 6);
  block_case_study_timetable(p);
  return p;
}

PlanProblem two_robot_building() {
  PlanProblem p;
  p.name = "two-robots";
  p.period = 24;
  p.add_place("C1", true);
  p.add_place("C2", true);
  for (const char* r : {"R1", "R2", "R3", "R4"}) p.add_room(r, 1, 12);
  p.add_room("R5", 1, 24);
  p.add_door("C1", "R1");
  p.add_door("R1", "R2");
  p.add_door("R1", "R3");
  p.add_door("R1", "R4");
  p.add_door("R1", "C2");
  p.add_door("C2", "R5");
  p.add_door("R5", "R4");
  p.add_robot("B1", "C1", 4, 3, 1, 4);
  p.add_robot("B2", "C2", 4, 3, 1, 4);
  block_case_study_timetable(p);
  return p;
}

PlanProblem scaled_3r11() {
  PlanProblem p;
  p.name = "scaled-3r11";
  p.period = 12;
  p.add_place("C1", true);
  for (int i = 1; i <= 11; ++i) p.add_room("R" + std::to_string(i), 1, 12);
  p.add_place("C2", true);
  p.add_place("C3", true);
  const char* doors[][2] = {{"C1", "R1"},  {"R1", "R2"},  {"R1", "R3"}, {"R1", "R4"}, {"R1", "R5"},
                            {"R5", "R6"},  {"R5", "R7"},  {"R5", "C2"}, {"R5", "R9"}, {"R9", "R8"},
                            {"R9", "R10"}, {"R9", "R11"}, {"R9", "C3"}, {"R4", "R6"}, {"R8", "R7"}};
  for (auto& d : doors) p.add_door(d[0], d[1]);
  p.add_robot("B1", "C1", 6, 2, 1, 6);
  p.add_robot("B2", "C2", 6, 2, 1, 6);
  p.add_robot("B3", "C3", 6, 2, 1, 6);
  block(p, "R1", 2, 4);
  block(p, "R2", 4, 6);
  block(p, "R3", 3, 5);
  block(p, "R4", 6, 7);
  block(p, "R6", 8, 10);
  block(p, "R10", 5, 7);
  return p;
}

}  // namespace recur::scenario
