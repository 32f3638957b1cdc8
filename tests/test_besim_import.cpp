// BeSimulator task import (docs/besim-import.md): the reader's exact Domain, every error path's
// message and position, annotation files and their merge, the simulator's refusal of
// unannotated APIs, and the verdicts of the fixture tasks under fixtures/besim/.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btcheck/domain/besim.hpp"
#include "btcheck/domain/domain.hpp"
#include "btcheck/domain/load.hpp"
#include "btcheck/sim/compiled_tree.hpp"
#include "btcheck/sim/problem.hpp"
#include "btcheck/sim/simulate.hpp"
#include "btcheck/tree/tree.hpp"
#include "input_error_text.hpp"

namespace {

using btcheck::domain::Domain;
using btcheck::domain::Formula;
using btcheck::testing::input_error_text;

const std::string kSource = BTCHECK_SOURCE_DIR;
const std::string kWater = kSource + "/fixtures/besim/water_plant/";
const std::string kMail = kSource + "/fixtures/besim/deliver_mail/";

std::string where(const btcheck::SourceLocation& at) {
  return std::to_string(at.line) + ":" + std::to_string(at.column);
}

std::vector<std::string> condition_names(const Domain& d) {
  std::vector<std::string> out;
  for (const auto& c : d.conditions)
    out.push_back(c.name);
  return out;
}

std::vector<std::string> action_names(const Domain& d) {
  std::vector<std::string> out;
  for (const auto& a : d.actions)
    out.push_back(a.name);
  return out;
}

// The error of a BeSimulator task (or any JSON domain) given as text, named "t.json".
std::string task_error(const std::string& text) {
  return input_error_text([&] { btcheck::domain::parse_domain_json(text, "t.json"); });
}

// A minimal valid task with `extra` spliced in before the closing brace.
std::string task_with(const std::string& extra) {
  return R"j({"name": "T", "bt_task": "Do it.", "action_node": {"go": {"description": "Go."}},)j"
         R"j( "condition_node": {"near?": "Near."})j" +
         extra + "}";
}

// The error of an annotation file given as text, as if it were `file` (relative `annotates`
// paths are resolved from its directory).
std::string annotation_error(const std::string& text, const std::string& file) {
  return input_error_text([&] { btcheck::domain::parse_domain_json(text, file); });
}

// ------------------------------------------------------------------------------------------
// The reader

TEST(BesimImport, ReadsTheTaskAsALibraryOfNamesAndDescriptions) {
  const std::string file = kWater + "besim_task.json";
  const Domain d = btcheck::domain::load_domain(file);
  EXPECT_EQ(d.name, "WaterPlant");
  EXPECT_EQ(d.description.rfind("The robot task is to water a potted plant.", 0), 0u);
  EXPECT_EQ(d.source_file, file);
  EXPECT_TRUE(d.types.empty());
  EXPECT_TRUE(d.constants.empty());
  EXPECT_TRUE(d.predicates.empty());
  EXPECT_TRUE(d.events.empty());
  EXPECT_TRUE(d.queries.empty());
  EXPECT_FALSE(d.predicates_are_conditions);

  EXPECT_EQ(condition_names(d),
            (std::vector<std::string>{"Can_in_gripper?", "IsNearCan?", "Can_is_full?",
                                      "IsNearSink?", "IsNearPlant?", "Plant_is_watered?"}));
  for (const auto& c : d.conditions) {
    EXPECT_FALSE(c.annotated) << c.name;
    EXPECT_TRUE(c.params.empty()) << c.name;
    EXPECT_EQ(c.where.file, file);
  }
  EXPECT_EQ(d.conditions[0].description, "Check if the watering can is in the robot's gripper.");
  EXPECT_EQ(where(d.conditions[0].where), "33:9");
  EXPECT_EQ(where(d.conditions[5].where), "38:9");

  EXPECT_EQ(action_names(d),
            (std::vector<std::string>{"move_to_can", "pick_up_can", "move_to_sink", "fill_can",
                                      "move_to_plant", "water_plant"}));
  for (const auto& a : d.actions) {
    EXPECT_FALSE(a.annotated) << a.name;
    EXPECT_TRUE(a.params.empty()) << a.name;
    EXPECT_TRUE(a.precondition.is_truth()) << a.name;
    EXPECT_TRUE(a.effects.empty()) << a.name;
    EXPECT_EQ(a.duration_ticks, 0) << a.name;
  }
  EXPECT_EQ(where(d.actions[0].where), "7:9");
  // null and "None" state no precondition; prose is kept, labelled, in the description.
  EXPECT_EQ(d.actions[0].description, "Robot moves to the shelf where the watering can stands.");
  EXPECT_EQ(d.actions[1].description,
            "Robot grasps the watering can with one gripper and lifts it off the shelf. "
            "Precondition: The robot is near the watering can.");
  EXPECT_EQ(d.actions[2].description, "Robot moves to the sink.");
  EXPECT_EQ(d.actions[5].description,
            "Robot tilts the watering can over the plant until the soil is wet; the can is then "
            "empty. Precondition: The robot is near the plant and holds a full watering can.");
}

TEST(BesimImport, IsRecognisedByContentWhateverTheFileIsCalled) {
  const Domain d = btcheck::domain::parse_besim_task(
      "\n{ \"id\": \"7\", \"name\": \"N\", \"bt_task\": \"\", \"action_node\": {},"
      " \"condition_node\": {\"ok?\": \"\"}}",
      "task.txt");
  EXPECT_EQ(d.name, "N");
  EXPECT_EQ(condition_names(d), std::vector<std::string>{"ok?"});
  EXPECT_TRUE(d.actions.empty());
  // The same text through the JSON domain loader.
  const Domain again = btcheck::domain::parse_domain_json(task_with(""), "t.json");
  EXPECT_EQ(condition_names(again), std::vector<std::string>{"near?"});
  EXPECT_EQ(action_names(again), std::vector<std::string>{"go"});
  EXPECT_FALSE(again.actions[0].annotated);
}

TEST(BesimImport, PreconditionSpellingsOfNone) {
  const Domain d = btcheck::domain::parse_domain_json(
      R"j({"name": "T", "bt_task": "", "condition_node": {}, "action_node": {)j"
      R"j("a": {"description": "A.", "precondition": "  none "},)j"
      R"j("b": {"description": "B.", "precondition": ""},)j"
      R"j("c": {"description": "", "precondition": "Holds x."},)j"
      R"j("d": {"description": "D.", "precondition": "NULL"}}})j",
      "t.json");
  ASSERT_EQ(d.actions.size(), 4u);
  EXPECT_EQ(d.actions[0].description, "A.");
  EXPECT_EQ(d.actions[1].description, "B.");
  EXPECT_EQ(d.actions[2].description, "Precondition: Holds x.");
  EXPECT_EQ(d.actions[3].description, "D.");
}

// ------------------------------------------------------------------------------------------
// Reader errors: exact message and position

// The notices of a domain read from text, one line each: "rule severity line:col message".
std::string notices_of(const Domain& d) {
  std::string out;
  for (const auto& n : d.notices)
    out += n.rule_id + " " + std::string(btcheck::to_string(n.severity)) + " " + where(n.begin) +
           " " + n.message + "\n";
  return out;
}

// BeSimulator reads the keys it needs and ignores the rest (some published tasks have an
// action key `precondition_name`), so an unknown key is a warning, not an error.
TEST(BesimImport, UnknownKeysAreWarningsWithADidYouMean) {
  const Domain d =
      btcheck::domain::parse_domain_json(task_with(R"j(, "bt_xml": "a.xml")j"), "t.json");
  EXPECT_EQ(notices_of(d),
            "BT034 warning 1:121 unknown key `bt_xml` in a BeSimulator task; did you mean "
            "`bt_xml_path`?\n");
  ASSERT_EQ(d.notices.size(), 1u);
  EXPECT_EQ(d.notices[0].begin.file, "t.json");
  EXPECT_EQ(d.notices[0].help,
            "BeSimulator reads only the keys it knows and btcheck ignores this one too; allowed "
            "keys: id, name, bt_task, bt_xml_path, action_node, condition_node");
  const Domain a = btcheck::domain::parse_domain_json(
      R"j({"name": "T", "bt_task": "", "condition_node": {},)j"
      "\n"
      R"j( "action_node": {"go": {"description": "Go.", "precondtion": null,)j"
      R"j( "precondition_name": "near?"}}})j",
      "t.json");
  EXPECT_EQ(notices_of(a),
            "BT034 warning 2:47 unknown key `precondtion` in action `go`; did you mean "
            "`precondition`?\n"
            "BT034 warning 2:68 unknown key `precondition_name` in action `go`; did you mean "
            "`precondition`?\n");
  ASSERT_EQ(action_names(a), std::vector<std::string>{"go"});
  EXPECT_EQ(a.actions[0].description, "Go.");  // the ignored keys add nothing
}

TEST(BesimImport, MissingAndMistypedValues) {
  EXPECT_EQ(task_error(R"j({"bt_task": "", "action_node": {}, "condition_node": {}})j"),
            "t.json:1:1: missing required key `name` in a BeSimulator task");
  EXPECT_EQ(task_error(R"j({"name": "T", "action_node": {}, "condition_node": {}})j"),
            "t.json:1:1: missing required key `bt_task` in a BeSimulator task");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {}})j"),
            "t.json:1:1: missing required key `condition_node` in a BeSimulator task");
  EXPECT_EQ(task_error(R"j({"name": "", "bt_task": "", "action_node": {}, "condition_node": {}})j"),
            "t.json:1:10: `name` must not be empty");
  EXPECT_EQ(task_error(task_with(R"j(, "id": [1])j")),
            "t.json:1:127: `id` must be an integer or a string, got array");
  EXPECT_EQ(task_error(task_with(R"j(, "id": 1.5)j")),
            "t.json:1:127: `id` must be an integer or a string, got number");
  EXPECT_EQ(task_error(task_with(R"j(, "bt_xml_path": 3)j")),
            "t.json:1:136: `bt_xml_path` must be a string, got number");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": 1, "action_node": {}, "condition_node": {}})j"),
            "t.json:1:26: `bt_task` must be a string, got number");
  EXPECT_EQ(
      task_error(R"j({"name": "T", "bt_task": "", "action_node": [], "condition_node": {}})j"),
      "t.json:1:45: `action_node` must be an object from node name to {description, "
      "precondition}, got array");
  EXPECT_EQ(
      task_error(R"j({"name": "T", "bt_task": "", "action_node": {}, "condition_node": ["a?"]})j"),
      "t.json:1:67: `condition_node` must be an object from node name to description, got "
      "array");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {"go": "Go."},)j"
                       R"j( "condition_node": {}})j"),
            "t.json:1:52: action `go` must be a JSON object, got string");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {"go": {}},)j"
                       R"j( "condition_node": {}})j"),
            "t.json:1:52: missing required key `description` in action `go`");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "condition_node": {},)j"
                       R"j( "action_node": {"go": {"description": "Go.", "precondition": 0}}})j"),
            "t.json:1:113: `precondition` must be a string, got number");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {},)j"
                       R"j( "condition_node": {"near?": {"description": "Near."}}})j"),
            "t.json:1:77: condition `near?` must map to its description (a string), got object");
}

TEST(BesimImport, DuplicateAndInvalidNames) {
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {},)j"
                       "\n"
                       R"j( "condition_node": {"a?": "A.", "a?": "again"}})j"),
            "t.json:2:33: duplicate key `a?` (first at 2:21)");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "condition_node": {"go": "Gone?"},)j"
                       "\n"
                       R"j( "action_node": {"go": {"description": "Go."}}})j"),
            "t.json:2:18: `go` is both a condition and an action; API names must be unique");
  EXPECT_EQ(task_error(R"j({"name": "T", "bt_task": "", "action_node": {},)j"
                       R"j( "condition_node": {"is near?": "Near."}})j"),
            "t.json:1:68: invalid condition name `is near?`: names must be non-empty and cannot "
            "contain spaces, parentheses or `;`");
}

TEST(BesimImport, ADomainFileWithAMisspeltKeyStaysADomainFile) {
  EXPECT_EQ(task_error(R"j({"domain": "d", "action_node": {}})j"),
            "t.json:1:17: unknown key `action_node` in a domain file");
}

// ------------------------------------------------------------------------------------------
// Annotation files

TEST(BesimImport, AnnotationGivesTheTaskItsSemantics) {
  const Domain d = btcheck::domain::load_domain(kWater + "annotation.json");
  EXPECT_EQ(d.name, "WaterPlant");  // no `domain` key: the task's name
  EXPECT_EQ(d.description.rfind("The robot task is to water a potted plant.", 0), 0u);
  EXPECT_EQ(d.source_file, kWater + "annotation.json");
  // The task's names in the task's order, each annotated, described by the task.
  EXPECT_EQ(condition_names(d),
            (std::vector<std::string>{"Can_in_gripper?", "IsNearCan?", "Can_is_full?",
                                      "IsNearSink?", "IsNearPlant?", "Plant_is_watered?"}));
  EXPECT_EQ(action_names(d),
            (std::vector<std::string>{"move_to_can", "pick_up_can", "move_to_sink", "fill_can",
                                      "move_to_plant", "water_plant"}));
  for (const auto& c : d.conditions)
    EXPECT_TRUE(c.annotated) << c.name;
  for (const auto& a : d.actions)
    EXPECT_TRUE(a.annotated) << a.name;
  EXPECT_EQ(d.conditions[1].description,
            "Check if the robot is near the watering can. Require a distance less than the "
            "gripper contact range of the robot to be considered near.");
  EXPECT_EQ(d.conditions[1].formula.kind, Formula::Kind::conjunction);
  EXPECT_EQ(d.conditions[0].formula.kind, Formula::Kind::atom);
  EXPECT_EQ(d.conditions[0].formula.predicate, "holding-can");
  // Entries are located in the annotation file.
  EXPECT_EQ(d.conditions[0].where.file, kWater + "annotation.json");
  EXPECT_EQ(where(d.conditions[0].where), "17:14");
  EXPECT_EQ(d.actions[3].description,
            "Robot holds the watering can under the tap until it is full. Precondition: The "
            "robot is near the sink and holds the watering can.");
  EXPECT_EQ(d.actions[3].precondition.kind, Formula::Kind::conjunction);
  ASSERT_EQ(d.actions[3].effects.size(), 1u);
  ASSERT_EQ(d.actions[3].effects[0].add.size(), 1u);
  EXPECT_EQ(d.actions[3].effects[0].add[0].predicate, "can-full");
  EXPECT_EQ(d.types.size(), 1u);
  EXPECT_EQ(d.constants.size(), 3u);
  EXPECT_EQ(d.predicates.size(), 5u);
}

TEST(BesimImport, AnnotationOverridesNameAndDescriptions) {
  const Domain d = btcheck::domain::load_domain(kMail + "annotation.json");
  EXPECT_EQ(d.name, "deliver_mail");
  EXPECT_EQ(d.description, "The DeliverMail BeSimulator task, annotated: moving takes two ticks.");
  ASSERT_EQ(d.actions.size(), 5u);
  EXPECT_EQ(d.actions[1].name, "Open_mailbox");
  EXPECT_EQ(d.actions[1].description,
            "The robot lifts the lid of the mailbox; an open lid stays open.");
  EXPECT_EQ(d.actions[0].duration_ticks, 2);
  EXPECT_EQ(d.actions[2].description,
            "The robot reaches into the open mailbox, grasps the letter and takes it out. "
            "Precondition: The robot is near the mailbox and the mailbox is open.");
}

TEST(BesimImport, APartialAnnotationLeavesTheRestUnannotated) {
  const Domain d = btcheck::domain::parse_domain_json(
      R"j({"annotates": "besim_task.json", "predicates": [{"name": "full"}],)j"
      R"j( "conditions": [{"name": "Can_is_full?", "formula": "(full)"}]})j",
      kWater + "partial.json");
  ASSERT_EQ(d.conditions.size(), 6u);
  for (const auto& c : d.conditions)
    EXPECT_EQ(c.annotated, c.name == "Can_is_full?") << c.name;
  for (const auto& a : d.actions)
    EXPECT_FALSE(a.annotated) << a.name;
  // Unannotated entries keep their place in the task file.
  EXPECT_EQ(d.conditions[0].where.file, kWater + "besim_task.json");
  EXPECT_EQ(d.conditions[2].where.file, kWater + "partial.json");
}

TEST(BesimImport, AnnotationErrors) {
  const std::string file = kWater + "inline.json";
  const std::string task = kWater + "besim_task.json";
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json", "predicates": [{"name": "f"}],)j"
                             "\n"
                             R"j( "conditions": [{"name": "fill_can", "formula": "(f)"}]})j",
                             file),
            file + ":2:26: `fill_can` is an action of BeSimulator task `" + task +
                "`, not a condition: annotate it under `actions`");
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json",)j"
                             "\n"
                             R"j( "actions": [{"name": "IsNearCan?"}]})j",
                             file),
            file + ":2:23: `IsNearCan?` is a condition of BeSimulator task `" + task +
                "`, not an action: annotate it under `conditions`");
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json",)j"
                             "\n"
                             R"j( "actions": [{"name": "fill_can"}, {"name": "fill_can"}]})j",
                             file),
            file + ":2:45: `fill_can` is annotated twice; first at " + file + ":2:23");
  EXPECT_EQ(annotation_error(R"j({"annotates": "missing.json"})j", file),
            file + ":1:15: `annotates` names `" + kWater + "missing.json`, which does not exist");
  EXPECT_EQ(annotation_error(R"j({"annotates": "task.json"})j", file),
            file + ":1:15: `annotates` names `" + kWater +
                "task.json`, which is not a BeSimulator task (a JSON object with `bt_task`, "
                "`action_node` and `condition_node`)");
  EXPECT_EQ(annotation_error(R"j({"annotates": ""})j", file),
            file + ":1:15: `annotates` must name the BeSimulator task file it annotates");
  EXPECT_EQ(annotation_error(R"j({"annotates": 1})j", file),
            file + ":1:15: `annotates` must be a string, got number");
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json", "domain": ""})j", file),
            file + ":1:44: `domain` must not be empty");
  // The annotation's own content is checked as any domain's.
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json",)j"
                             "\n"
                             R"j( "conditions": [{"name": "IsNearCan?", "formula": "(near)"}]})j",
                             file),
            file + ":2:52: unknown predicate `near`");
}

// The variants of one task (its good / badlogic / unreachable des files) list different names;
// one annotation serves them all, and annotates what a variant lacks with a note, not an error.
TEST(BesimImport, AnAnnotationMayCoverNamesTheTaskLacks) {
  const std::string file = kWater + "inline.json";
  const std::string task = kWater + "besim_task.json";
  const Domain d = btcheck::domain::parse_domain_json(
      R"j({"annotates": "besim_task.json", "predicates": [{"name": "f"}],)j"
      "\n"
      R"j( "conditions": [{"name": "Can_is_ful?", "formula": "(f)"}],)j"
      "\n"
      R"j( "actions": [{"name": "rinse_can"}, {"name": "fill_can", "effect": "(f)"}]})j",
      file);
  EXPECT_EQ(notices_of(d),
            "BT035 note 2:26 the annotation of `Can_is_ful?` is not used: it is not a condition "
            "of BeSimulator task `" +
                task +
                "`; did you mean `Can_is_full?`?\n"
                "BT035 note 3:23 the annotation of `rinse_can` is not used: it is not an action "
                "of BeSimulator task `" +
                task + "`\n");
  EXPECT_EQ(d.notices[0].begin.file, file);
  EXPECT_EQ(d.notices[1].help,
            "one annotation may serve every variant of a task, so it may annotate names this one "
            "lacks; its actions: move_to_can, pick_up_can, move_to_sink, fill_can, "
            "move_to_plant, water_plant");
  // The task's names only, annotated where the annotation says so.
  EXPECT_EQ(condition_names(d),
            (std::vector<std::string>{"Can_in_gripper?", "IsNearCan?", "Can_is_full?",
                                      "IsNearSink?", "IsNearPlant?", "Plant_is_watered?"}));
  for (const auto& c : d.conditions)
    EXPECT_FALSE(c.annotated) << c.name;
  EXPECT_EQ(action_names(d),
            (std::vector<std::string>{"move_to_can", "pick_up_can", "move_to_sink", "fill_can",
                                      "move_to_plant", "water_plant"}));
  EXPECT_TRUE(d.actions[3].annotated);
  // An unused annotation must still be right: another variant uses it.
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json",)j"
                             "\n"
                             R"j( "conditions": [{"name": "Can_is_ful?", "formula": "(ful)"}]})j",
                             file),
            file + ":2:53: unknown predicate `ful`");
  // Annotated twice stays an error, used or not.
  EXPECT_EQ(annotation_error(R"j({"annotates": "besim_task.json",)j"
                             "\n"
                             R"j( "actions": [{"name": "rinse"}, {"name": "rinse"}]})j",
                             file),
            file + ":2:42: `rinse` is annotated twice; first at " + file + ":2:23");
}

const std::string kPool = kSource + "/fixtures/besim/clean_pool/";

// One annotation (fixtures/besim/clean_pool/annotation.json, which names good/des.json) applied
// to each variant's des file with DomainOptions::annotates (the CLI's --annotates).
Domain pool_variant(const std::string& variant) {
  btcheck::domain::DomainOptions options;
  options.annotates = kPool + variant + "/des.json";
  return btcheck::domain::load_domain(kPool + "annotation.json", options);
}

TEST(BesimImport, OneAnnotationServesEveryVariantOfATask) {
  const Domain good = pool_variant("good");
  EXPECT_EQ(notices_of(good), "");
  EXPECT_EQ(good.actions.size(), 9u);
  const Domain bad = pool_variant("badlogic");
  EXPECT_EQ(action_names(bad), (std::vector<std::string>{
                                   "pick_up_brush", "pick_up_detergent", "move_to_pool",
                                   "ApplyDetergent", "ScrubPoolWithBrush",
                                   "Place_brush_detergent_to_floor", "TurnOnFaucetandRinsePool"}));
  for (const auto& a : bad.actions)
    EXPECT_TRUE(a.annotated) << a.name;
  // The variant's own warning (its `precondition_name`), then the notes.
  EXPECT_EQ(notices_of(bad),
            "BT034 warning 7:98 unknown key `precondition_name` in action `pick_up_brush`; did "
            "you mean `precondition`?\n"
            "BT035 note 24:14 the annotation of `IsNearBrush?` is not used: it is not a condition "
            "of BeSimulator task `" +
                kPool +
                "badlogic/des.json`\n"
                "BT035 note 25:14 the annotation of `IsNearDetergent?` is not used: it is not a "
                "condition of BeSimulator task `" +
                kPool +
                "badlogic/des.json`\n"
                "BT035 note 30:14 the annotation of `move_to_brush` is not used: it is not an "
                "action of BeSimulator task `" +
                kPool +
                "badlogic/des.json`\n"
                "BT035 note 35:14 the annotation of `move_to_detergent` is not used: it is not an "
                "action of BeSimulator task `" +
                kPool + "badlogic/des.json`\n");
  EXPECT_EQ(bad.notices[0].begin.file, kPool + "badlogic/des.json");
  EXPECT_EQ(bad.notices[1].begin.file, kPool + "annotation.json");
  const Domain unreachable = pool_variant("unreachable");
  EXPECT_EQ(unreachable.actions.size(), 7u);
  EXPECT_EQ(unreachable.notices.size(), 3u);
}

TEST(BesimImport, AnnotatesOptionErrors) {
  auto error = [](const std::string& domain, const std::string& annotates) {
    btcheck::domain::DomainOptions options;
    options.annotates = annotates;
    return input_error_text([&] { btcheck::domain::load_domain(domain, options); });
  };
  EXPECT_EQ(error(kPool + "annotation.json", kPool + "missing.json"),
            "--annotates: `--annotates` names `" + kPool + "missing.json`, which does not exist");
  EXPECT_EQ(error(kPool + "annotation.json", kPool + "task.json"),
            "--annotates: `--annotates` names `" + kPool +
                "task.json`, which is not a BeSimulator task (a JSON object with `bt_task`, "
                "`action_node` and `condition_node`)");
  EXPECT_EQ(error(kPool + "good/des.json", kPool + "badlogic/des.json"),
            "--annotates: `--annotates` applies to an annotation file, and `" + kPool +
                "good/des.json` is none: it is a BeSimulator task itself");
  EXPECT_EQ(error(kSource + "/fixtures/json/kitchen.domain.json", kPool + "good/des.json"),
            "--annotates: `--annotates` applies to an annotation file, and `" + kSource +
                "/fixtures/json/kitchen.domain.json` is none: it is a domain file without "
                "`annotates`");
  EXPECT_EQ(error(kSource + "/fixtures/verify/rooms.pddl", kPool + "good/des.json"),
            "--annotates: `--annotates` applies to an annotation file, and `" + kSource +
                "/fixtures/verify/rooms.pddl` is none: it is a PDDL domain");
}

// ------------------------------------------------------------------------------------------
// Simulation

btcheck::sim::SimulationResult simulate(const std::string& tree, const std::string& domain,
                                        const std::string& task) {
  auto [d, t] = btcheck::domain::load_domain_and_task(domain, task);
  btcheck::sim::GroundProblem problem(d, t);
  const auto document = btcheck::tree::load_tree_file(tree);
  const auto registry = btcheck::sim::NodeKindRegistry::builtin();
  const auto compiled = btcheck::sim::compile_tree(document, problem, registry);
  btcheck::sim::SimulationOptions options;
  options.threads = 1;
  return btcheck::sim::simulate(compiled, options);
}

std::string refusal(const std::string& tree, const std::string& domain, const std::string& task) {
  try {
    simulate(tree, domain, task);
  } catch (const btcheck::InputError& e) {
    return to_string(e.where()) + ": " + e.message() + "\nhelp: " + e.help();
  }
  return "simulated";
}

TEST(BesimImport, TheSimulatorRefusesUnannotatedApis) {
  const std::string task = kWater + "besim_task.json";
  EXPECT_EQ(refusal(kWater + "good.xml", task, kWater + "names_only_task.json"),
            kWater +
                "good.xml:3:9: cannot simulate: 11 APIs of the tree have no effect "
                "annotation: `Can_in_gripper?` (condition), `IsNearCan?` (condition), "
                "`move_to_can` (action), `pick_up_can` (action), `Can_is_full?` "
                "(condition), `IsNearSink?` (condition), `move_to_sink` (action), "
                "`fill_can` (action), and 3 more\n"
                "help: `" +
                task +
                "` gives only names and descriptions; give them a "
                "formula or effects in an annotation file (a JSON domain whose "
                "\"annotates\" names `" +
                task +
                "`, docs/besim-import.md) and pass that "
                "file as --domain");
}

TEST(BesimImport, TheRefusalNamesOnlyTheUnannotatedApisTheTreeUses) {
  // An annotation without `fill_can` and `Can_is_full?` (the other names as in annotation.json).
  const std::string partial = kSource + "/fixtures/besim/water_plant/partial_annotation.json";
  const std::string task = kWater + "besim_task.json";
  EXPECT_EQ(refusal(kWater + "good.xml", partial, kWater + "task.json"),
            kWater +
                "good.xml:13:9: cannot simulate: 2 APIs of the tree have no effect "
                "annotation: `Can_is_full?` (condition), `fill_can` (action)\n"
                "help: `" +
                task +
                "` gives only names and descriptions; give them a "
                "formula or effects in an annotation file (a JSON domain whose "
                "\"annotates\" names `" +
                task +
                "`, docs/besim-import.md) and pass that "
                "file as --domain");
  // A tree that uses only annotated names simulates.
  EXPECT_EQ(refusal(kWater + "fetch_can.xml", partial, kWater + "task.json"), "simulated");
}

void expect_counts(const btcheck::sim::SimulationResult& r, uint64_t good, uint64_t bad_logic) {
  using btcheck::sim::Verdict;
  EXPECT_EQ(r.initial_states, good + bad_logic);
  EXPECT_EQ(r.counts[static_cast<int>(Verdict::good)], good);
  EXPECT_EQ(r.counts[static_cast<int>(Verdict::bad_logic)], bad_logic);
  EXPECT_EQ(r.counts[static_cast<int>(Verdict::unreachable)], 0u);
  EXPECT_EQ(r.counts[static_cast<int>(Verdict::stuck)], 0u);
}

TEST(BesimImport, WaterPlantVerdicts) {
  const std::string domain = kWater + "annotation.json", task = kWater + "task.json";
  const auto good = simulate(kWater + "good.xml", domain, task);
  EXPECT_EQ(good.verdict, btcheck::sim::Verdict::good);
  expect_counts(good, 6, 0);
  // Waters before filling: fails from every state with an empty can.
  const auto bad = simulate(kWater + "bad_order.xml", domain, task);
  EXPECT_EQ(bad.verdict, btcheck::sim::Verdict::bad_logic);
  expect_counts(bad, 3, 3);
  ASSERT_FALSE(bad.counterexamples.empty());
  EXPECT_EQ(bad.counterexamples[0].reason,
            "`water_plant()` at " + kWater +
                "bad_order.xml:16:5 failed: precondition does not hold: `(can-full)` is false "
                "(`fill_can` can make it true)");
  EXPECT_EQ(input_error_text([&] { simulate(kWater + "bad_unknown_node.xml", domain, task); }),
            kWater +
                "bad_unknown_node.xml:13:9: unknown node type `can_is_full?`: neither a "
                "built-in node nor an API of the domain; did you mean `Can_is_full?`?");
}

btcheck::sim::SimulationResult simulate_pool(const std::string& variant) {
  btcheck::domain::DomainOptions options;
  options.annotates = kPool + variant + "/des.json";
  auto [d, t] = btcheck::domain::load_domain_and_task(kPool + "annotation.json",
                                                      kPool + "task.json", options);
  btcheck::sim::GroundProblem problem(d, t);
  const auto document = btcheck::tree::load_tree_file(kPool + variant + "/tree.xml");
  const auto registry = btcheck::sim::NodeKindRegistry::builtin();
  const auto compiled = btcheck::sim::compile_tree(document, problem, registry);
  btcheck::sim::SimulationOptions sim_options;
  sim_options.threads = 1;
  return btcheck::sim::simulate(compiled, sim_options);
}

// The published attribute style (`class` on every node), one annotation for three variants.
TEST(BesimImport, CleanPoolVariantsVerdicts) {
  using btcheck::sim::Verdict;
  const auto good = simulate_pool("good");
  EXPECT_EQ(good.verdict, Verdict::good);
  EXPECT_EQ(good.counts[static_cast<int>(Verdict::good)], 3u);
  // Never walks to the brush or the detergent (its des file has no move_to_* at all).
  const auto bad = simulate_pool("badlogic");
  EXPECT_EQ(bad.verdict, Verdict::bad_logic);
  EXPECT_EQ(bad.counts[static_cast<int>(Verdict::bad_logic)], 3u);
  ASSERT_FALSE(bad.counterexamples.empty());
  EXPECT_EQ(bad.counterexamples[0].reason,
            "`pick_up_detergent()` at " + kPool +
                "badlogic/tree.xml:8:9 failed: precondition does not hold: `(robot-at "
                "detergent_spot)` is false");
  // Succeeds holding both things, the pool never rinsed: every unmet goal atom is named.
  const auto unreachable = simulate_pool("unreachable");
  EXPECT_EQ(unreachable.verdict, Verdict::unreachable);
  EXPECT_EQ(unreachable.counts[static_cast<int>(Verdict::unreachable)], 3u);
  ASSERT_FALSE(unreachable.counterexamples.empty());
  EXPECT_EQ(unreachable.counterexamples[0].reason,
            "the root returned SUCCESS but the goal does not hold: `(pool-clean)` is false and "
            "`(holding-brush)` is true and `(holding-detergent)` is true");
}

TEST(BesimImport, DeliverMailVerdicts) {
  const std::string domain = kMail + "annotation.json", task = kMail + "task.json";
  const auto good = simulate(kMail + "good.xml", domain, task);
  EXPECT_EQ(good.verdict, btcheck::sim::Verdict::good);
  expect_counts(good, 6, 0);
  // Takes the letter without opening the mailbox.
  const auto bad = simulate(kMail + "bad_no_open.xml", domain, task);
  EXPECT_EQ(bad.verdict, btcheck::sim::Verdict::bad_logic);
  expect_counts(bad, 3, 3);
}

}  // namespace
