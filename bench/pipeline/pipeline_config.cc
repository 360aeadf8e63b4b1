#include "bench/pipeline/pipeline_config.h"

#include <algorithm>
#include <functional>
#include <memory>

#include "solvers/formulation/formulation_registry.h"

namespace trajlab {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A stage section that names its type: the reader and the allowed types (for the
// "missing section" message and for documenting every type).
struct StageSection {
  const char* key;
  std::function<std::vector<std::string>()> types;
};

const std::vector<StageSection>& StageSections() {
  static const std::vector<StageSection> sections = {
      {"search", SearchTypes},       {"simplify", SimplifyTypes},
      {"corridor", CorridorTypes},   {"timealloc", TimeAllocTypes},
      {"formulation", FormulationTypes}, {"qp", QpTypes},
  };
  return sections;
}

ConfigLocation TypeLocation(const ConfigValue& root, const std::string& section) {
  const ConfigValue* s = root.Find(section);
  const ConfigValue* type = s ? s->Find("type") : nullptr;
  return type ? type->location() : s ? s->location() : root.location();
}

[[noreturn]] void Incompatible(const ConfigValue& root, const std::string& section,
                               const std::string& why) {
  throw ConfigError(TypeLocation(root, section).ToString() + ": " + why);
}

std::vector<std::string> CorridorGeneratorTypesWithoutNone() {
  std::vector<std::string> names = CorridorTypes();
  names.erase(std::remove(names.begin(), names.end(), kNoCorridor), names.end());
  return names;
}

// The registered formulations whose QPs have equality rows only (default options).
std::vector<std::string> EqualityOnlyFormulations() {
  std::vector<std::string> names;
  for (const std::string& name : FormulationTypes()) {
    if (!FormulationRegistry().Create(name)->traits().has_inequality_rows) names.push_back(name);
  }
  return names;
}

// Combinations of individually valid sections that cannot run together, judged from what
// the formulation declares (FormulationTraits) and what the backend can do (QpCapabilities).
void CheckStageCombination(const ConfigValue& root, const PipelineConfig& c) {
  const std::unique_ptr<TrajectoryFormulation> formulation = CreateFormulation(c.formulation);
  const FormulationTraits traits = formulation->traits();
  const std::string& type = c.formulation.type;
  if (traits.needs_corridor && !c.corridor.enabled()) {
    Incompatible(root, "formulation",
                 "formulation.type " + type + " needs a corridor, but corridor.type is "
                 "none; allowed corridor types: " +
                     Join(CorridorGeneratorTypesWithoutNone()));
  }
  if (!traits.needs_corridor && c.corridor.enabled()) {
    Incompatible(root, "corridor",
                 "corridor.type " + c.corridor.type + ": formulation.type " + type +
                     " runs through the waypoints and uses no corridor; set corridor.type: none");
  }
  if (traits.has_inequality_rows) {
    const std::unique_ptr<QpSolver> solver = CreateQpSolver(c.qp);
    if (!solver->capabilities().inequality_constraints) {
      Incompatible(root, "qp",
                   "qp.type " + c.qp.type +
                       " solves equality-constrained QPs only, but " + type +
                       " has inequality rows (corridor and limits); use it with formulation.type " +
                       Join(EqualityOnlyFormulations()));
    }
  }
  std::string why;
  if (!formulation->SupportsLimits(c.robot.limits, &why)) Incompatible(root, "formulation", why);
  if (c.timeopt.type != "single" && traits.retries_infeasible) {
    Incompatible(root, "timeopt",
                 "timeopt.type " + c.timeopt.type + " chooses the durations itself, but " + type +
                     " also retries infeasible QPs (formulation.time_scaling_retry.max_tries > "
                     "0); set max_tries: 0");
  }
}

}  // namespace

const std::vector<std::string>& PipelineConfigSections() {
  static const std::vector<std::string> sections = {
      "name",        "plan", "map",     "robot",        "search",  "simplify", "corridor",
      "timealloc", "formulation", "qp", "timeopt", "verification", "metrics"};
  return sections;
}

PipelineConfig ReadPipelineConfig(const ConfigValue& root) {
  const ConfigLocation where = root.location();
  if (!root.is_map()) {
    throw ConfigError(where.ToString() + ": a config must be a map of sections, got '" +
                      root.ToFlowText() + "'");
  }
  const std::vector<std::string>& allowed = PipelineConfigSections();
  for (const auto& [key, value] : root.members()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw ConfigError(value.location().ToString() + ": unknown section '" + key +
                        "'; allowed: " + Join(allowed));
    }
  }
  for (const StageSection& stage : StageSections()) {
    const ConfigValue* section = root.Find(stage.key);
    if (section == nullptr || section->is_null()) {
      throw ConfigError(where.ToString() + ": missing section '" + stage.key + "' (" +
                        stage.key + ".type is required; allowed: " + Join(stage.types()) + ")");
    }
  }

  PipelineConfig c;
  c.source = where.file;
  const ConfigValue* name = root.Find("name");
  if (name == nullptr || name->is_null()) {
    throw ConfigError(where.ToString() +
                      ": missing key 'name' (names the configuration in reports)");
  }
  if (name->kind() != ConfigValue::Kind::kScalar || name->scalar().empty()) {
    throw ConfigError(name->location().ToString() + ": name: expected a non-empty string, got '" +
                      name->ToFlowText() + "'");
  }
  c.name = name->scalar();
  c.plan = ReadPlanSection(root.Find("plan"));
  c.map = ReadMapSection(root.Find("map"));
  c.robot = ReadRobotSection(root.Find("robot"));
  c.search = ReadSearchSection(root.Find("search"));
  c.simplify = ReadSimplifySection(root.Find("simplify"));
  c.corridor = ReadCorridorSection(root.Find("corridor"));
  c.timealloc = ReadTimeAllocSection(root.Find("timealloc"));
  c.formulation = ReadFormulationSection(root.Find("formulation"));
  c.qp = ReadQpSection(root.Find("qp"));
  c.timeopt = ReadTimeOptSection(root.Find("timeopt"));
  c.verification = ReadVerificationSection(root.Find("verification"));
  c.metrics = ReadMetricsSection(root.Find("metrics"));
  CheckStageCombination(root, c);
  c.flow_text = root.ToFlowText();
  return c;
}

PipelineConfig LoadPipelineConfig(const std::string& path) {
  return ReadPipelineConfig(LoadConfigFile(path));
}

ConfigSchema PipelineConfigSchema() {
  ConfigSchema schema;
  schema.Add({"(top level)", "name", "string", "", "", "",
              "name of the configuration, reported with every run (required)"});
  ReadPlanSection(nullptr, &schema);
  ReadMapSection(nullptr, &schema);
  ReadRobotSection(nullptr, &schema);
  const ConfigLocation nowhere{"<schema>", 0, 0};
  // A stage section is read once per type (a synthetic section holding only `type`), so the
  // schema holds the shared keys once and every type's own keys under "section[type]".
  auto document = [&](const std::vector<std::string>& types,
                      const std::function<void(const ConfigValue*)>& read) {
    for (const std::string& type : types) {
      ConfigValue section = ConfigValue::Map(nowhere);
      section.Set("type", ConfigValue::Scalar(type, nowhere));
      read(&section);
    }
  };
  document(SearchTypes(), [&](const ConfigValue* s) { ReadSearchSection(s, &schema); });
  document(SimplifyTypes(), [&](const ConfigValue* s) { ReadSimplifySection(s, &schema); });
  document(CorridorTypes(), [&](const ConfigValue* s) { ReadCorridorSection(s, &schema); });
  document(TimeAllocTypes(), [&](const ConfigValue* s) { ReadTimeAllocSection(s, &schema); });
  document(FormulationTypes(),
           [&](const ConfigValue* s) { ReadFormulationSection(s, &schema); });
  document(QpTypes(), [&](const ConfigValue* s) { ReadQpSection(s, &schema); });
  document(TimeOptTypes(), [&](const ConfigValue* s) { ReadTimeOptSection(s, &schema); });
  ReadVerificationSection(nullptr, &schema);
  ReadMetricsSection(nullptr, &schema);
  return schema;
}

std::string PipelineConfigMarkdown() { return PipelineConfigSchema().ToMarkdown(); }

}  // namespace trajlab
