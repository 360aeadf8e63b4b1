// The JSON problem format: an exact (bitwise) round trip including infinities, and a
// specific message for every kind of malformed document.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "solvers/qp/qp_json.h"

namespace trajlab {
namespace {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void ExpectBitwiseEqual(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(SameBits(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
  }
}

void ExpectBitwiseEqual(const SparseMatrix& a, const SparseMatrix& b, const char* what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  ASSERT_EQ(a.nonZeros(), b.nonZeros()) << what;
  for (int k = 0; k <= a.outerSize(); ++k) EXPECT_EQ(a.outerIndexPtr()[k], b.outerIndexPtr()[k]);
  for (int k = 0; k < a.nonZeros(); ++k) {
    EXPECT_EQ(a.innerIndexPtr()[k], b.innerIndexPtr()[k]) << what;
    EXPECT_TRUE(SameBits(a.valuePtr()[k], b.valuePtr()[k])) << what << " value " << k;
  }
}

// Awkward doubles: non-terminating binary fractions, extremes, −0, a subnormal.
QpProblem AwkwardProblem() {
  QpProblem p;
  p.name = "awkward \"name\" with ünïcode";
  Eigen::MatrixXd P(3, 3);
  P << 1.0 / 3.0, 0.1, 0.0, 0.1, 2e-300, 0.0, 0.0, 0.0, 1.7976931348623157e308;
  p.P = SparseMatrix(P.triangularView<Eigen::Upper>().toDenseMatrix().sparseView());
  p.P.makeCompressed();
  p.q = Eigen::Vector3d(-0.0, std::numeric_limits<double>::denorm_min(), M_PI);
  p.c = -1e-17;
  Eigen::MatrixXd A(4, 3);
  A << 1, 0, 2.5, 0, -1.0 / 7.0, 0, 1e-5, 0, 1, 3, 3, 3;
  p.A = A.sparseView();
  p.A.makeCompressed();
  p.l = Eigen::Vector4d(-INFINITY, 0.3, -2.0, 5.0);
  p.u = Eigen::Vector4d(INFINITY, 0.3, INFINITY, 5.0);
  return p;
}

TEST(QpJsonTest, RoundTripIsBitwiseExactIncludingInfinities) {
  const QpProblem p = AwkwardProblem();
  for (int indent : {-1, 1}) {
    QpProblem back;
    std::string error;
    ASSERT_TRUE(QpProblemFromJson(QpProblemToJson(p, indent), &back, &error)) << error;
    EXPECT_EQ(back.name, p.name);
    ExpectBitwiseEqual(back.P, p.P, "P");
    ExpectBitwiseEqual(back.A, p.A, "A");
    ExpectBitwiseEqual(back.q, p.q, "q");
    ExpectBitwiseEqual(back.l, p.l, "l");
    ExpectBitwiseEqual(back.u, p.u, "u");
    EXPECT_TRUE(SameBits(back.c, p.c));
    // Dumping again gives the same text.
    EXPECT_EQ(QpProblemToJson(back, indent), QpProblemToJson(p, indent));
  }
  // Infinities are the strings "inf" / "-inf".
  const nlohmann::json doc = nlohmann::json::parse(QpProblemToJson(p));
  EXPECT_EQ(doc["l"][0], "-inf");
  EXPECT_EQ(doc["u"][0], "inf");
  EXPECT_EQ(doc["format"], "trajlab_qp");
}

TEST(QpJsonTest, FullSymmetricPIsWrittenAsItsUpperTriangle) {
  QpProblem p = AwkwardProblem();
  Eigen::Matrix3d full;
  full << 2, 1, 0, 1, 2, 0, 0, 0, 1;
  p.P = full.sparseView();
  QpProblem back;
  std::string error;
  ASSERT_TRUE(QpProblemFromJson(QpProblemToJson(p), &back, &error)) << error;
  EXPECT_EQ(Eigen::MatrixXd(back.P), Eigen::MatrixXd(full.triangularView<Eigen::Upper>()));
}

TEST(QpJsonTest, FileRoundTrip) {
  const QpProblem p = AwkwardProblem();
  const std::string path = testing::TempDir() + "/qp_json_test.json";
  std::string error;
  ASSERT_TRUE(WriteQpProblemJson(p, path, &error)) << error;
  QpProblem back;
  ASSERT_TRUE(ReadQpProblemJson(path, &back, &error)) << error;
  ExpectBitwiseEqual(back.u, p.u, "u");
  std::remove(path.c_str());
  EXPECT_FALSE(ReadQpProblemJson(path, &back, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  EXPECT_FALSE(WriteQpProblemJson(p, "/nonexistent-dir/x.json", &error));
}

// A valid 2-variable, 1-row document to break one piece at a time.
nlohmann::json ValidDocument() {
  return nlohmann::json::parse(R"({
    "format": "trajlab_qp", "version": 1, "name": "t", "n": 2, "m": 1,
    "P": {"colptr": [0, 1, 3], "rowind": [0, 0, 1], "values": [2, 0.5, 1]},
    "q": [1, -1], "c": 0,
    "A": {"colptr": [0, 1, 2], "rowind": [0, 0], "values": [1, 1]},
    "l": ["-inf"], "u": [1]
  })");
}

TEST(QpJsonTest, ValidDocumentLoads) {
  QpProblem p;
  std::string error;
  ASSERT_TRUE(QpProblemFromJson(ValidDocument().dump(), &p, &error)) << error;
  EXPECT_EQ(p.num_variables(), 2);
  EXPECT_EQ(p.num_constraints(), 1);
  EXPECT_EQ(p.l[0], -INFINITY);
  EXPECT_EQ(p.P.coeff(0, 1), 0.5);
  EXPECT_EQ(ValidateQpProblem(p), "");
}

TEST(QpJsonTest, MalformedDocumentsGiveSpecificMessages) {
  using nlohmann::json;
  std::map<std::string, std::function<void(json*)>> cases = {
      {"missing key 'q'", [](json* d) { d->erase("q"); }},
      {"missing key 'rowind' in A", [](json* d) { (*d)["A"].erase("rowind"); }},
      {"'format' must be \"trajlab_qp\"", [](json* d) { (*d)["format"] = "osqp"; }},
      {"unsupported 'version' 2", [](json* d) { (*d)["version"] = 2; }},
      {"'n' must be a non-negative integer", [](json* d) { (*d)["n"] = -1; }},
      {"'q' has 3 entries, expected 2", [](json* d) { (*d)["q"].push_back(0); }},
      {"'l' has 0 entries, expected 1", [](json* d) { (*d)["l"] = json::array(); }},
      {"P.colptr has 2 entries, expected 3", [](json* d) { (*d)["P"]["colptr"] = {0, 3}; }},
      {"P.colptr is not monotone at index 2", [](json* d) { (*d)["P"]["colptr"] = {0, 2, 1}; }},
      {"P.colptr[0] must be 0", [](json* d) { (*d)["P"]["colptr"] = {1, 1, 3}; }},
      {"A.colptr ends at 1 but there are 2 entries",
       [](json* d) { (*d)["A"]["colptr"] = {0, 1, 1}; }},
      {"A.values has 1 entries but A.rowind has 2",
       [](json* d) { (*d)["A"]["values"] = {1}; }},
      {"A.rowind[1] = 4 is out of range [0, 1)", [](json* d) { (*d)["A"]["rowind"][1] = 4; }},
      {"row indices of column 1 are not strictly increasing",
       [](json* d) { (*d)["P"]["rowind"] = {0, 1, 0}; }},
      {"below the diagonal",
       [](json* d) {
         (*d)["P"] = json::parse(R"({"colptr": [0, 2, 3], "rowind": [0, 1, 1], "values": [2, 1, 1]})");
       }},
      {"q[1] must be a number or one of", [](json* d) { (*d)["q"][1] = "infinity"; }},
      {"A.rowind[0] is not an integer", [](json* d) { (*d)["A"]["rowind"][0] = 0.5; }},
      {"the document must be a JSON object", [](json* d) { *d = json::array(); }},
  };
  for (auto& [expected, mutate] : cases) {
    json doc = ValidDocument();
    mutate(&doc);
    QpProblem p;
    std::string error;
    EXPECT_FALSE(QpProblemFromJson(doc.dump(), &p, &error)) << expected;
    EXPECT_NE(error.find(expected), std::string::npos)
        << "expected \"" << expected << "\", got \"" << error << "\"";
  }
  QpProblem p;
  std::string error;
  EXPECT_FALSE(QpProblemFromJson("{\"format\": ", &p, &error));
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  // Found by fuzz_qp_json (issue 19): a number beyond double's range threw out of the reader.
  error.clear();
  EXPECT_FALSE(QpProblemFromJson("{\"c\": 88888888e8888888}", &p, &error));
  EXPECT_NE(error.find("not valid JSON"), std::string::npos) << error;
  EXPECT_NE(error.find("number overflow"), std::string::npos) << error;
}

}  // namespace
}  // namespace trajlab
