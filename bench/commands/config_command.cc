#include "bench/commands/config_command.h"

#include <fstream>
#include <sstream>

#include "bench/commands/exit_codes.h"
#include "core/config/config_value.h"
#include "bench/pipeline/pipeline_config.h"

namespace trajlab {
namespace {

bool ReadFile(const std::string& path, std::string* text) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream os;
  os << file.rdbuf();
  *text = os.str();
  return true;
}

// [begin, end) of the block: after the begin marker's line, up to the end marker.
bool FindBlock(const std::string& document, std::size_t* begin, std::size_t* end) {
  const std::size_t marker = document.find(kConfigSchemaBeginMarker);
  if (marker == std::string::npos) return false;
  const std::size_t line_end = document.find('\n', marker);
  if (line_end == std::string::npos) return false;
  const std::size_t stop = document.find(kConfigSchemaEndMarker, line_end);
  if (stop == std::string::npos) return false;
  *begin = line_end + 1;
  *end = stop;
  return true;
}

}  // namespace

bool ExtractGeneratedBlock(const std::string& document, std::string* block) {
  std::size_t begin = 0, end = 0;
  if (!FindBlock(document, &begin, &end)) return false;
  *block = document.substr(begin, end - begin);
  return true;
}

bool ReplaceGeneratedBlock(const std::string& document, const std::string& block,
                           std::string* updated) {
  std::size_t begin = 0, end = 0;
  if (!FindBlock(document, &begin, &end)) return false;
  *updated = document.substr(0, begin) + block + document.substr(end);
  return true;
}

int RunConfigSchemaCommand(const ConfigSchemaArgs& args, std::ostream& out, std::ostream& err) {
  if (!args.check_path.empty() && !args.update_path.empty()) {
    err << "config-schema: --check and --update exclude each other\n";
    return kExitBadInput;
  }
  const std::string generated = PipelineConfigMarkdown();
  if (args.check_path.empty() && args.update_path.empty()) {
    out << generated;
    return kExitSuccess;
  }
  const std::string& path = args.check_path.empty() ? args.update_path : args.check_path;
  std::string document;
  if (!ReadFile(path, &document)) {
    err << "config-schema: cannot read '" << path << "'\n";
    return kExitBadInput;
  }
  if (!args.check_path.empty()) {
    std::string block;
    if (!ExtractGeneratedBlock(document, &block)) {
      err << "config-schema: '" << path << "' has no generated block (markers "
          << kConfigSchemaBeginMarker << " ... " << kConfigSchemaEndMarker << ")\n";
      return kExitFailed;
    }
    if (block != generated) {
      err << "config-schema: '" << path
          << "' is out of date; run: trajlab config-schema --update " << path << "\n";
      return kExitFailed;
    }
    out << path << " is up to date\n";
    return kExitSuccess;
  }
  std::string updated;
  if (!ReplaceGeneratedBlock(document, generated, &updated)) {
    err << "config-schema: '" << path << "' has no generated block (markers "
        << kConfigSchemaBeginMarker << " ... " << kConfigSchemaEndMarker << ")\n";
    return kExitBadInput;
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << updated;
  if (!file) {
    err << "config-schema: cannot write '" << path << "'\n";
    return kExitBadInput;
  }
  out << "updated " << path << "\n";
  return kExitSuccess;
}

int RunConfigCheckCommand(const ConfigCheckArgs& args, std::ostream& out, std::ostream& err) {
  try {
    const PipelineConfig c = LoadPipelineConfig(args.config);
    out << args.config << ": ok: " << c.name << ": search " << c.search.type << ", simplify "
        << c.simplify.type << ", corridor " << c.corridor.type << ", timealloc "
        << c.timealloc.type << ", formulation " << c.formulation.type << ", timeopt " << c.timeopt.type << ", qp "
        << c.qp.type << "\n";
    return kExitSuccess;
  } catch (const ConfigError& e) {
    err << "config-check: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace trajlab
