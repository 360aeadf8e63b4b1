#include "solvers/qp/internal/ipopt_pass_through.h"

#include <IpRegOptions.hpp>

#include "solvers/qp/internal/pass_through_options.h"

namespace trajlab {
namespace qp_internal {
bool SetIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                    const std::string& text, std::string* why) {
  auto fail = [&](const std::string& what) {
    if (why) *why = "Ipopt option '" + name + "' " + what;
    return false;
  };
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app.RegOptions()->GetOption(name);
  if (Ipopt::IsNull(option)) {
    if (why) *why = "unknown Ipopt option '" + name + "' (not in Ipopt's option registry)";
    return false;
  }
  // Ipopt registers the HSL, Pardiso and WSMP solvers too, but Debian's build has only MUMPS:
  // the others fail to load or abort at the first solve (docs/qp_backends.md).
  if (name == "linear_solver" && text != "mumps") {
    return fail("accepts only mumps in this build (Debian's Ipopt ships no other), not '" + text +
                "'");
  }
  Ipopt::OptionsList& options = *app.Options();
  switch (option->Type()) {
    case Ipopt::OT_Number: {
      double value = 0.0;
      if (!ParseNumberText(text, &value)) return fail("expects a number, got '" + text + "'");
      if (!option->IsValidNumberSetting(value)) {
        return fail("does not accept " + text + " (outside Ipopt's range for it)");
      }
      if (!options.SetNumericValue(name, value)) return fail("was refused by Ipopt");
      return true;
    }
    case Ipopt::OT_Integer: {
      int value = 0;
      if (!ParseIntegerText(text, &value)) return fail("expects an integer, got '" + text + "'");
      if (!option->IsValidIntegerSetting(value)) {
        return fail("does not accept " + text + " (outside Ipopt's range for it)");
      }
      if (!options.SetIntegerValue(name, value)) return fail("was refused by Ipopt");
      return true;
    }
    case Ipopt::OT_String: {
      if (!option->IsValidStringSetting(text)) {
        std::string allowed;
        for (const auto& entry : option->GetValidStrings()) {
          allowed += (allowed.empty() ? "" : ", ") + entry.value_;
        }
        return fail("does not accept '" + text + "'; Ipopt allows: " + allowed);
      }
      if (!options.SetStringValue(name, text)) return fail("was refused by Ipopt");
      return true;
    }
    default:
      return fail("has a type trajlab cannot set");
  }
}

}  // namespace qp_internal
}  // namespace trajlab
