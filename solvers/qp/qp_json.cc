#include "solvers/qp/qp_json.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

namespace trajlab {

namespace {

using nlohmann::json;

constexpr const char* kFormatName = "trajlab_qp";
constexpr int kFormatVersion = 1;

// JSON has no infinities or NaN: those travel as strings.
json EncodeNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

json EncodeVector(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(EncodeNumber(v[i]));
  return out;
}

json EncodeCsc(const SparseMatrix& matrix) {
  SparseMatrix m = matrix;
  m.makeCompressed();
  json colptr = json::array();
  json rowind = json::array();
  json values = json::array();
  for (Eigen::Index k = 0; k <= m.outerSize(); ++k) colptr.push_back(m.outerIndexPtr()[k]);
  for (Eigen::Index k = 0; k < m.nonZeros(); ++k) {
    rowind.push_back(m.innerIndexPtr()[k]);
    values.push_back(EncodeNumber(m.valuePtr()[k]));
  }
  return json{{"colptr", colptr}, {"rowind", rowind}, {"values", values}};
}

// Reads a JSON document into a QpProblem, remembering the first error.
class Decoder {
 public:
  explicit Decoder(const json& root) : root_(root) {}

  bool Decode(QpProblem* problem, std::string* error);

 private:
  bool Fail(const std::string& what) {
    error_ = what;
    return false;
  }
  const json* Key(const json& object, const char* key, const std::string& where);
  bool Count(const json& object, const char* key, int* value);
  bool Number(const json& value, const std::string& where, double* out);
  bool Vector(const char* key, int expected_size, Eigen::VectorXd* out);
  bool Csc(const char* key, int rows, int cols, bool upper_only, SparseMatrix* out);

  const json& root_;
  std::string error_;
};

const json* Decoder::Key(const json& object, const char* key, const std::string& where) {
  auto it = object.find(key);
  if (it == object.end()) {
    Fail("missing key '" + std::string(key) + "'" + (where.empty() ? "" : " in " + where));
    return nullptr;
  }
  return &*it;
}

bool Decoder::Count(const json& object, const char* key, int* value) {
  const json* v = Key(object, key, "");
  if (!v) return false;
  if (!v->is_number_integer() || v->get<long long>() < 0 ||
      v->get<long long>() > std::numeric_limits<int>::max()) {
    return Fail("'" + std::string(key) + "' must be a non-negative integer");
  }
  *value = static_cast<int>(v->get<long long>());
  return true;
}

bool Decoder::Number(const json& value, const std::string& where, double* out) {
  if (value.is_number()) {
    *out = value.get<double>();
    return true;
  }
  if (value.is_string()) {
    const std::string& s = value.get_ref<const std::string&>();
    if (s == "inf") {
      *out = INFINITY;
      return true;
    }
    if (s == "-inf") {
      *out = -INFINITY;
      return true;
    }
    if (s == "nan") {
      *out = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
  }
  return Fail(where + " must be a number or one of \"inf\", \"-inf\", \"nan\" (got " +
              value.dump() + ")");
}

bool Decoder::Vector(const char* key, int expected_size, Eigen::VectorXd* out) {
  const json* v = Key(root_, key, "");
  if (!v) return false;
  if (!v->is_array()) return Fail("'" + std::string(key) + "' must be an array");
  if (static_cast<int>(v->size()) != expected_size) {
    std::ostringstream os;
    os << "'" << key << "' has " << v->size() << " entries, expected " << expected_size;
    return Fail(os.str());
  }
  out->resize(expected_size);
  for (int i = 0; i < expected_size; ++i) {
    if (!Number((*v)[i], std::string(key) + "[" + std::to_string(i) + "]", &(*out)[i])) {
      return false;
    }
  }
  return true;
}

bool Decoder::Csc(const char* key, int rows, int cols, bool upper_only, SparseMatrix* out) {
  const std::string name(key);
  const json* m = Key(root_, key, "");
  if (!m) return false;
  if (!m->is_object()) return Fail("'" + name + "' must be an object {colptr, rowind, values}");
  const json* colptr = Key(*m, "colptr", name);
  const json* rowind = colptr ? Key(*m, "rowind", name) : nullptr;
  const json* values = rowind ? Key(*m, "values", name) : nullptr;
  if (!values) return false;
  if (!colptr->is_array() || !rowind->is_array() || !values->is_array()) {
    return Fail(name + ".colptr, .rowind and .values must be arrays");
  }
  if (static_cast<int>(colptr->size()) != cols + 1) {
    std::ostringstream os;
    os << name << ".colptr has " << colptr->size() << " entries, expected " << cols + 1;
    return Fail(os.str());
  }
  const std::size_t nnz = rowind->size();
  if (values->size() != nnz) {
    std::ostringstream os;
    os << name << ".values has " << values->size() << " entries but " << name << ".rowind has "
       << nnz;
    return Fail(os.str());
  }
  std::vector<int> ptr(cols + 1);
  for (int k = 0; k <= cols; ++k) {
    const json& e = (*colptr)[k];
    if (!e.is_number_integer()) return Fail(name + ".colptr[" + std::to_string(k) + "] is not an integer");
    const long long v = e.get<long long>();
    if (k == 0 && v != 0) return Fail(name + ".colptr[0] must be 0");
    if (k > 0 && v < ptr[k - 1]) {
      return Fail(name + ".colptr is not monotone at index " + std::to_string(k));
    }
    if (v > static_cast<long long>(nnz)) {
      return Fail(name + ".colptr[" + std::to_string(k) + "] exceeds the number of entries");
    }
    ptr[k] = static_cast<int>(v);
  }
  if (ptr[cols] != static_cast<int>(nnz)) {
    std::ostringstream os;
    os << name << ".colptr ends at " << ptr[cols] << " but there are " << nnz << " entries";
    return Fail(os.str());
  }
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(nnz);
  for (int col = 0; col < cols; ++col) {
    long long previous = -1;
    for (int p = ptr[col]; p < ptr[col + 1]; ++p) {
      const json& e = (*rowind)[p];
      const std::string where = name + ".rowind[" + std::to_string(p) + "]";
      if (!e.is_number_integer()) return Fail(where + " is not an integer");
      const long long row = e.get<long long>();
      if (row < 0 || row >= rows) {
        std::ostringstream os;
        os << where << " = " << row << " is out of range [0, " << rows << ")";
        return Fail(os.str());
      }
      if (row <= previous) {
        return Fail(where + ": row indices of column " + std::to_string(col) +
                    " are not strictly increasing (unsorted or duplicate)");
      }
      if (upper_only && row > col) {
        return Fail(where + ": entry (" + std::to_string(row) + ", " + std::to_string(col) +
                    ") is below the diagonal; " + name + " holds the upper triangle only");
      }
      previous = row;
      double value;
      if (!Number((*values)[p], name + ".values[" + std::to_string(p) + "]", &value)) {
        return false;
      }
      triplets.emplace_back(static_cast<int>(row), col, value);
    }
  }
  out->resize(rows, cols);
  out->setFromTriplets(triplets.begin(), triplets.end());
  out->makeCompressed();
  return true;
}

bool Decoder::Decode(QpProblem* problem, std::string* error) {
  auto finish = [&](bool ok) {
    if (!ok && error) *error = error_;
    return ok;
  };
  if (!root_.is_object()) return finish(Fail("the document must be a JSON object"));
  const json* format = Key(root_, "format", "");
  if (!format) return finish(false);
  if (!format->is_string() || format->get<std::string>() != kFormatName) {
    return finish(Fail(std::string("'format' must be \"") + kFormatName + "\""));
  }
  const json* version = Key(root_, "version", "");
  if (!version) return finish(false);
  if (!version->is_number_integer() || version->get<long long>() != kFormatVersion) {
    return finish(Fail("unsupported 'version' " + version->dump() + " (this reader knows " +
                       std::to_string(kFormatVersion) + ")"));
  }
  QpProblem p;
  if (auto it = root_.find("name"); it != root_.end()) {
    if (!it->is_string()) return finish(Fail("'name' must be a string"));
    p.name = it->get<std::string>();
  }
  int n = 0;
  int m = 0;
  if (!Count(root_, "n", &n) || !Count(root_, "m", &m)) return finish(false);
  if (!Csc("P", n, n, /*upper_only=*/true, &p.P)) return finish(false);
  if (!Vector("q", n, &p.q)) return finish(false);
  const json* c = Key(root_, "c", "");
  if (!c || !Number(*c, "c", &p.c)) return finish(false);
  if (!Csc("A", m, n, /*upper_only=*/false, &p.A)) return finish(false);
  if (!Vector("l", m, &p.l) || !Vector("u", m, &p.u)) return finish(false);
  *problem = std::move(p);
  return finish(true);
}

}  // namespace

std::string QpProblemToJson(const QpProblem& problem, int indent) {
  json root;
  root["format"] = kFormatName;
  root["version"] = kFormatVersion;
  root["name"] = problem.name;
  root["n"] = problem.num_variables();
  root["m"] = problem.num_constraints();
  root["P"] = EncodeCsc(UpperTriangle(problem.P));
  root["q"] = EncodeVector(problem.q);
  root["c"] = EncodeNumber(problem.c);
  root["A"] = EncodeCsc(problem.A);
  root["l"] = EncodeVector(problem.l);
  root["u"] = EncodeVector(problem.u);
  // Invalid UTF-8 in the name must not throw: replace it.
  return root.dump(indent, ' ', false, json::error_handler_t::replace) + "\n";
}

bool QpProblemFromJson(const std::string& text, QpProblem* problem, std::string* error) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double's range
    if (error) *error = std::string("not valid JSON: ") + e.what();
    return false;
  }
  Decoder decoder(root);
  return decoder.Decode(problem, error);
}

bool WriteQpProblemJson(const QpProblem& problem, const std::string& path, std::string* error) {
  std::ofstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open for writing";
    return false;
  }
  file << QpProblemToJson(problem);
  file.close();
  if (!file) {
    if (error) *error = path + ": write error";
    return false;
  }
  return true;
}

bool ReadQpProblemJson(const std::string& path, QpProblem* problem, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    if (error) *error = path + ": cannot open the file";
    return false;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  std::string why;
  if (!QpProblemFromJson(contents.str(), problem, &why)) {
    if (error) *error = path + ": " + why;
    return false;
  }
  return true;
}

}  // namespace trajlab
