// Reading round files (docs/outputs.md, "Round files as input"): a valid file read back
// whole, and every kind of malformed file, one row each, with the place the error names.
#include "mrta/io/round_reader.hpp"
#include "mrta/core/error.hpp"

#include <gmock/gmock.h>

#include <cmath>
#include <string>
#include <vector>

namespace mrta::io {
namespace {

using ::testing::HasSubstr;

// Line 1 "{", then one key per line: tasks on line 2, agents on 3, bids on 4.
std::string round_text(const std::string& tasks, const std::string& agents, const std::string& bids,
                       const std::string& extra = "") {
  return "{\n\"tasks\": " + tasks + ",\n\"agents\": " + agents + ",\n\"bids\": " + bids + extra + "\n}\n";
}

const std::string kTasks = R"([{"id": 4, "x": 1.5, "y": 2}, {"id": 9}])";
const std::string kAgents = R"([{"id": 0, "current_task": null}, {"id": 3}])";

TEST(RoundReader, ReadsTasksAgentsBidsAndTheRecordedProgram) {
  const std::string text = round_text(kTasks, kAgents,
                                      R"([{"agent": 3, "tasks": [9, 4], "utility": 369.8, "reward": 510},
                                          {"agent": 0, "tasks": [4], "utility": null}])",
                                      ",\n\"time\": 35, \"program\": {\"objective\": 369.8, \"bound\": 370}");
  const RoundFile r = parse_round(text, "r.json");
  EXPECT_EQ(r.time, 35);
  EXPECT_EQ(r.tasks, (std::vector<TaskId>{4, 9}));
  EXPECT_EQ(r.agents, (std::vector<AgentId>{0, 3}));
  ASSERT_EQ(r.bids.size(), 2u);
  EXPECT_EQ(r.bids[0].agent, 3);
  EXPECT_EQ(r.bids[0].tasks, (std::vector<TaskId>{9, 4}));
  EXPECT_DOUBLE_EQ(r.bids[0].utility, 369.8);
  EXPECT_TRUE(std::isinf(r.bids[1].utility) && r.bids[1].utility < 0);  // null: never a winner
  ASSERT_TRUE(r.program_objective.has_value());
  EXPECT_DOUBLE_EQ(*r.program_objective, 369.8);
}

struct BadRound {
  const char* label;
  std::string text;
  std::string place;  // "LINE:COL" the message must start with after the file name
  std::string expected;
};

std::vector<BadRound> bad_rounds() {
  const std::string bid = R"([{"agent": 0, "tasks": [4], "utility": 1}])";
  return {
      {"syntax", "{\n\"tasks\": [\n", "3:1", "JSON syntax error"},
      {"YAML syntax", "tasks: [\n", "2:1", "YAML syntax error"},
      {"duplicate key", round_text(kTasks, kAgents, bid, ",\n\"tasks\": []"), "5:1",
       "duplicate key 'tasks' in the round (first at line 2)"},
      {"fractional task id", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4.0], "utility": 1}])"), "4:33",
       "bids[0].tasks[0] must be an integer, got 4.0"},
      {"task id as a string", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": ["4"], "utility": 1}])"), "4:33",
       "bids[0].tasks[0] must be an integer, got the string \"4\""},
      {"utility out of double range", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4], "utility": 1e999}])"),
       "4:48", "bids[0].utility must be a finite number, got 1e999"},
      {"utility beyond what winner determination takes",
       round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4], "utility": 2e15}])"), "4:48",
       "bids[0].utility must be within -1e15..1e15, got 2e15"},
      {"YAML: a list that holds itself", "tasks: &t [*t]\n", "1:8",
       "this value holds itself through an alias: it has no JSON form"},
      {"too many tasks in a bid", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4, 9, 4], "utility": 1}])"),
       "4:32", "bids[0].tasks must have 0..2 entries, got 3"},
      {"YAML: misspelt bid key", "tasks: [{id: 4}]\nagents: [{id: 0}]\nbids:\n  - {agent: 0, taks: [4], utility: 1}\n",
       "4:16", "unknown key 'taks' in bids[0]"},
      {"not a map", "[1, 2]\n", "1:1", "the round must be a map of keys"},
      {"no tasks", "{\n\"agents\": [], \"bids\": []\n}\n", "1:1", "the round has no 'tasks' list"},
      {"unknown key", round_text(kTasks, kAgents, bid, ",\n\"bidz\": []"), "5:1", "unknown key 'bidz' in the round"},
      {"tasks not a list", round_text("{}", kAgents, bid), "2:10", "tasks must be a list"},
      {"task without id", round_text(R"([{"x": 1}])", kAgents, bid), "2:11", "tasks[0] has no 'id'"},
      {"repeated task id", round_text(R"([{"id": 4}, {"id": 4}])", kAgents, bid), "2:29",
       "tasks[1].id 4 repeats tasks[0]"},
      {"negative agent id", round_text(kTasks, R"([{"id": -1}])", bid), "3:19", "agents[0].id must be in 0.."},
      {"bid of an unlisted agent", round_text(kTasks, kAgents, R"([{"agent": 7, "tasks": [4], "utility": 1}])"), "4:20",
       "bids[0].agent 7 is not listed in 'agents'"},
      {"bid on an unannounced task", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4, 5], "utility": 1}])"),
       "4:36", "bids[0].tasks[1]: task 5 is not announced in 'tasks'"},
      {"task twice in a bid", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4, 4], "utility": 1}])"), "4:36",
       "bids[0].tasks[1]: task 4 appears twice in the bid"},
      {"bid without utility", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4]}])"), "4:10",
       "bids[0] has no 'utility'"},
      {"utility not a number", round_text(kTasks, kAgents, R"([{"agent": 0, "tasks": [4], "utility": "lots"}])"),
       "4:48", "bids[0].utility must be a"},
      {"misspelt bid key", round_text(kTasks, kAgents, R"([{"agent": 0, "taks": [4], "utility": 1}])"), "4:23",
       "unknown key 'taks' in bids[0]; did you mean 'tasks'?"},
  };
}

TEST(RoundReader, MalformedFilesNameThePlace) {
  for (const BadRound& c : bad_rounds()) {
    try {
      parse_round(c.text, "round.json");
      ADD_FAILURE() << c.label << ": no error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("round.json:" + c.place + ": ")) << c.label;
      EXPECT_THAT(e.what(), HasSubstr(c.expected)) << c.label;
    }
  }
}

TEST(RoundReader, YamlAndJsonFormsReadTheSame) {
  // A round written by hand in YAML reads as its JSON form does.
  const std::string json = round_text(kTasks, kAgents,
                                      R"([{"agent": 3, "tasks": [9, 4], "utility": 369.8},
                                          {"agent": 0, "tasks": [4], "utility": null}])",
                                      ",\n\"time\": 35");
  const std::string yaml =
      "time: 35\ntasks:\n  - {id: 4, x: 1.5, y: 2}\n  - id: 9\nagents: [{id: 0}, {id: 3}]\n"
      "bids:\n  - agent: 3\n    tasks: [9, 4]\n    utility: 369.8\n"
      "  - {agent: 0, tasks: [4], utility: ~}\n";
  const RoundFile a = parse_round(json, "r.json"), b = parse_round(yaml, "r.yaml");
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.tasks, b.tasks);
  EXPECT_EQ(a.agents, b.agents);
  ASSERT_EQ(a.bids.size(), b.bids.size());
  for (std::size_t i = 0; i < a.bids.size(); ++i) {
    EXPECT_EQ(a.bids[i].agent, b.bids[i].agent);
    EXPECT_EQ(a.bids[i].tasks, b.bids[i].tasks);
    EXPECT_EQ(a.bids[i].utility, b.bids[i].utility);
  }
  EXPECT_FALSE(b.program_objective.has_value());
}

TEST(RoundReader, MissingFileIsAnInputError) { EXPECT_THROW(read_round("/nonexistent/round-5.json"), InputError); }

}  // namespace
}  // namespace mrta::io
