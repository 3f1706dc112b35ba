#include "fixtures.h"

#include "clip/text/bpe_tokenizer.h"

#include <zlib.h>

#include <fstream>
#include <sstream>

namespace ig::clip::testing {

const nlohmann::json& expected() {
  static const nlohmann::json j = [] {
    std::ifstream in(fixture("expected.json"));
    return nlohmann::json::parse(in);
  }();
  return j;
}

torch::Tensor tensor_from_json(const nlohmann::json& j) {
  std::vector<float> v;
  std::vector<int64_t> shape = {static_cast<int64_t>(j.size())};
  if (!j.empty() && j[0].is_array()) shape.push_back(static_cast<int64_t>(j[0].size()));
  for (const auto& row : j) {
    if (row.is_array())
      for (const auto& x : row) v.push_back(static_cast<float>(x.get<double>()));
    else v.push_back(static_cast<float>(row.get<double>()));
  }
  return torch::tensor(v).reshape(shape);
}

torch::Tensor expected_tokens() {
  std::vector<int64_t> ids;
  for (const auto& t : expected()["texts"])
    for (const auto& x : t["token_ids"]) ids.push_back(x.get<int64_t>());
  return torch::tensor(ids).reshape({-1, 77});
}

void write_hf_tokenizer_files(const std::string& dir) {
  const auto openai = ig::clip::BpeTokenizer::from_openai_vocab(fixture("bpe_simple_vocab_16e6.txt.gz"));
  nlohmann::json vocab = nlohmann::json::object();
  for (int64_t i = 0; i < openai.vocab_size(); ++i) vocab[openai.token_string(i)] = i;
  std::ofstream(dir + "/vocab.json") << vocab.dump();
  gzFile f = gzopen(fixture("bpe_simple_vocab_16e6.txt.gz").c_str(), "rb");
  std::string text;
  char buf[65536];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, n);
  gzclose(f);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);  // header
  std::ofstream m(dir + "/merges.txt");
  m << "#version: 0.2\n";
  for (int i = 0; i < 48894 && std::getline(lines, line); ++i) m << line << "\n";
}

std::string check_close(const torch::Tensor& a0, const torch::Tensor& b0) {
  torch::Tensor a = a0.to(torch::kFloat64), b = b0.to(torch::kFloat64);
  if (a.sizes() != b.sizes()) return "shape " + c10::str(a.sizes()) + " vs " + c10::str(b.sizes());
  torch::Tensor excess = (a - b).abs() - (1e-5 + 1e-4 * b.abs());
  const int64_t worst = excess.flatten().argmax().item<int64_t>();
  if (excess.flatten()[worst].item<double>() <= 0) return "";
  std::ostringstream o;
  o << "element " << worst << ": " << a.flatten()[worst].item<double>() << " vs " << b.flatten()[worst].item<double>()
    << " (max |a-b| " << (a - b).abs().max().item<double>() << ")";
  return o.str();
}

}  // namespace ig::clip::testing
