// Ipopt's own options set by name from a config (qp: {type: ipopt, ipopt_options: {...}}),
// checked against Ipopt's own option registry: the option must exist and the text must parse
// as its registered type (number, integer or one of its strings) within its registered range;
// linear_solver only as mumps (the one solver Debian's Ipopt ships).
// Private to the ipopt backend (ipopt_options.cc, ipopt_solver.cc): it includes Ipopt.
#pragma once

#include <string>

#include <IpIpoptApplication.hpp>

namespace trajlab {
namespace qp_internal {

// Sets option `name` to `text` in `app`'s options list. False with a message naming the
// option (unknown, wrong type, out of range, or refused by Ipopt) otherwise.
bool SetIpoptOption(Ipopt::IpoptApplication& app, const std::string& name,
                    const std::string& text, std::string* why);

}  // namespace qp_internal
}  // namespace trajlab
