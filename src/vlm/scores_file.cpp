#include "vlm/scores_file.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>

#include "core/files/atomic_file.h"
#include "core/error.h"
#include "core/files/sha256.h"
#include "data/hdf5/global_heap_check.h"
#include "data/hdf5/h5_io.h"
#include "data/hdf5/h5_lock.h"
#include "data/hdf5/object_header_check.h"
#include "data/hdf5/symbol_table_check.h"

namespace ig {

namespace {

std::string dims_str(const std::vector<int64_t>& d) {
  std::string s = "[";
  for (size_t i = 0; i < d.size(); ++i) s += (i ? "," : "") + std::to_string(d[i]);
  return s + "]";
}

bool has_link(const H5::H5File& f, const std::string& name) {
  return H5Lexists(f.getId(), name.c_str(), H5P_DEFAULT) > 0;
}

// A dataset's shape, checked against what the file can hold before anything
// is allocated: a corrupt dataspace can claim dimensions whose product
// overflows int64_t (undefined behaviour; a fuzzer finding) or needs more
// memory than exists. The values must come from the file's bytes, at most
// deflate's largest ratio (1032:1) smaller, plus 1 MiB for fill values.
std::vector<int64_t> dataset_dims(const H5::DataSet& ds, const std::string& name, const std::string& where) {
  const H5::DataSpace sp = ds.getSpace();
  std::vector<hsize_t> d(sp.getSimpleExtentNdims());
  sp.getSimpleExtentDims(d.data());
  const std::vector<int64_t> dims(d.begin(), d.end());
  uint64_t count = 1;
  for (const hsize_t n : d) {
    if (n > 0 && count > (uint64_t{1} << 40) / n) fail(where, name, "shape " + dims_str(dims) + " is too large");
    count *= n;
  }
  const uint64_t bytes = count * 4, stored = H5Dget_storage_size(ds.getId());
  if (bytes > stored * 1032 + (uint64_t{1} << 20))
    fail(where, name,
         "shape " + dims_str(dims) + " needs " + std::to_string(bytes) + " bytes; the file stores " +
             std::to_string(stored) + " for it (corrupt dataspace?)");
  return dims;
}

Array<float> read_floats(const H5::H5File& f, const std::string& name, int rank, const std::string& where) {
  h5::check_child_object_header(f.getId(), name);
  const H5::DataSet ds = f.openDataSet(name);
  if (ds.getTypeClass() != H5T_FLOAT) fail(where, name, "expected a float dataset");
  h5::check_value_size(ds.getId(), where, name);
  Array<float> a(dataset_dims(ds, name, where));
  if (a.ndim() != rank)
    fail(where, name, "expected " + std::to_string(rank) + " dimensions, found shape " + dims_str(a.shape));
  if (a.size() > 0) ds.read(a.data.data(), H5::PredType::NATIVE_FLOAT);
  return a;
}

std::vector<int32_t> read_ints(const H5::H5File& f, const std::string& name, const std::string& where) {
  h5::check_child_object_header(f.getId(), name);
  const H5::DataSet ds = f.openDataSet(name);
  if (ds.getTypeClass() != H5T_INTEGER) fail(where, name, "expected an integer dataset");
  h5::check_value_size(ds.getId(), where, name);
  const auto d = dataset_dims(ds, name, where);
  if (d.size() != 1) fail(where, name, "expected 1 dimension, found shape " + dims_str(d));
  std::vector<int32_t> v(d[0]);
  if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_INT32);
  return v;
}

// Objects without modification times: equal scores give equal bytes.
H5::DSetCreatPropList untimed() {
  H5::DSetCreatPropList p;
  H5Pset_obj_track_times(p.getId(), 0);
  return p;
}

void write_floats(H5::H5File& f, const std::string& name, const Array<float>& a) {
  std::vector<hsize_t> d(a.shape.begin(), a.shape.end());
  H5::DataSpace sp(static_cast<int>(d.size()), d.data());
  H5::DataSet ds = f.createDataSet(name, H5::PredType::IEEE_F32LE, sp, untimed());
  ds.write(a.data.data(), H5::PredType::NATIVE_FLOAT);
}

void write_str_attr(H5::H5File& f, const std::string& name, const std::string& v) {
  H5::StrType t(H5::PredType::C_S1, H5T_VARIABLE);
  H5::Attribute a = f.createAttribute(name, t, H5::DataSpace(H5S_SCALAR));
  a.write(t, v);
}

template <typename T>
void write_num_attr(H5::H5File& f, const std::string& name, const H5::PredType& file_type,
                    const H5::PredType& mem_type, T v) {
  H5::Attribute a = f.createAttribute(name, file_type, H5::DataSpace(H5S_SCALAR));
  a.write(mem_type, &v);
}

bool has_attr(const H5::H5File& f, const std::string& name) { return f.attrExists(name); }

// After open_h5's check_attributes and the caller's check_global_heaps.
std::string read_str_attr(const H5::H5File& f, const std::string& name, const std::string& fallback,
                          const std::string& where) {
  return h5::read_string_attribute_unchecked(f.getId(), name, where).value_or(fallback);
}

double read_num_attr(const H5::H5File& f, const std::string& name, double fallback, const std::string& where) {
  if (!has_attr(f, name)) return fallback;
  H5::Attribute a = f.openAttribute(name);
  if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
    fail(where, "attribute " + name, "expected a number");
  double v = 0;
  a.read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

// Opening a file that is not HDF5 (or is truncated) must read as one clear line.
H5::H5File open_h5(const std::string& path) {
  H5::Exception::dontPrint();
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "", "not a readable HDF5 file");
  h5::check_root_object_header(path);  // libhdf5 reads it while opening (data/hdf5/object_header_check.h)
  H5::H5File f(path, H5F_ACC_RDONLY);
  h5::check_attributes(f.getId(), path);  // the root's, before any is looked up or read
  h5::check_symbol_table(f.getId(), path, "/");  // before its links are looked up (fuzz_scores, Run 7)
  return f;
}

void check_finite(const float* p, int64_t n, const std::string& where, const std::string& what) {
  for (int64_t j = 0; j < n; ++j)
    if (!std::isfinite(p[j])) fail(where, what, "frame " + std::to_string(j) + " is " + (std::isnan(p[j]) ? "NaN" : "infinite"));
}

}  // namespace

void validate_scores(const Scores& s, const std::string& where) {
  if (s.scores.ndim() != 4) fail(where, "scores", "expected shape [N,K,M,Tmax], found " + dims_str(s.scores.shape));
  const int64_t N = s.N(), K = s.K(), M = s.M(), Tmax = s.Tmax();
  if (N < 1 || K < 1 || M < 1 || Tmax < 1) fail(where, "scores", "has an empty dimension: " + dims_str(s.scores.shape));
  if (static_cast<int64_t>(s.lengths.size()) != N)
    fail(where, "lengths", "has " + std::to_string(s.lengths.size()) + " entries, scores has N = " + std::to_string(N));
  for (int64_t i = 0; i < N; ++i)
    if (s.lengths[i] < 1 || s.lengths[i] > Tmax)
      fail(where, "lengths[" + std::to_string(i) + "]",
           std::to_string(s.lengths[i]) + " is outside [1, Tmax = " + std::to_string(Tmax) + "]");
  for (int64_t i = 0; i < N; ++i)
    for (int64_t k = 0; k < K; ++k)
      for (int64_t m = 0; m < M; ++m)
        check_finite(s.series(i, k, m), s.lengths[i], where,
                     "scores: trajectory " + std::to_string(i) + ", concept " + std::to_string(k) + ", paraphrase " +
                         std::to_string(m));
  if (!std::isfinite(s.logit_scale) || s.logit_scale <= 0) fail(where, "logit_scale", "must be a finite number > 0");
  if (s.frame_stride < 1) fail(where, "frame_stride", "must be >= 1");
  if (!s.image_embeddings.empty()) {
    const auto& e = s.image_embeddings;
    if (e.ndim() != 3 || e.dim(0) != N || e.dim(1) != Tmax)
      fail(where, "image_embeddings",
           "expected shape [N=" + std::to_string(N) + ", Tmax=" + std::to_string(Tmax) + ", D], found " + dims_str(e.shape));
    const int64_t D = e.dim(2);
    for (int64_t i = 0; i < N; ++i)
      check_finite(e.data.data() + i * Tmax * D, s.lengths[i] * D, where,
                   "image_embeddings: trajectory " + std::to_string(i) + " (entry index)");
  }
  if (!s.text_embeddings.empty()) {
    const auto& e = s.text_embeddings;
    if (s.image_embeddings.empty()) fail(where, "text_embeddings", "present without image_embeddings");
    if (e.ndim() != 3 || e.dim(0) != K || e.dim(1) != M || e.dim(2) != s.image_embeddings.dim(2))
      fail(where, "text_embeddings",
           "expected shape [K=" + std::to_string(K) + ", M=" + std::to_string(M) +
               ", D=" + std::to_string(s.image_embeddings.dim(2)) + "], found " + dims_str(e.shape));
    check_finite(e.data.data(), e.size(), where, "text_embeddings (entry index)");
  }
}

void validate_scores_against(const Scores& s, const std::string& where, const std::vector<int64_t>& demo_lengths,
                             int K, int M) {
  const int64_t N = static_cast<int64_t>(demo_lengths.size());
  if (N == 0) fail(where, "N", "the demo file has no episodes");
  if (s.N() != N)
    fail(where, "scores: dimension N", "has " + std::to_string(s.N()) + " trajectories, the demo file " + std::to_string(N));
  if (s.K() != K)
    fail(where, "scores: dimension K", "has " + std::to_string(s.K()) + " concepts, the concept spec " + std::to_string(K));
  if (s.M() != M)
    fail(where, "scores: dimension M",
         "has " + std::to_string(s.M()) + " paraphrases per concept, the concept spec " + std::to_string(M));
  for (int64_t i = 0; i < N; ++i) {
    if (s.lengths[i] != demo_lengths[i] + 1)
      fail(where, "lengths[" + std::to_string(i) + "]",
           "is " + std::to_string(s.lengths[i]) + " frames, the demo's trajectory " + std::to_string(i) + " has " +
               std::to_string(demo_lengths[i] + 1) + " observations (T+1)");
    if (K > demo_lengths[i] + 1)
      fail(where, "K", "K = " + std::to_string(K) + " key states cannot fit in trajectory " + std::to_string(i) +
                           " with only " + std::to_string(demo_lengths[i] + 1) + " observations");
  }
}

void validate_scores_against(const Scores& s, const std::string& where, const DemoReader& demos,
                             const ConceptSpec& spec) {
  std::vector<int64_t> lengths;
  for (int64_t i = 0; i < demos.size(); ++i) lengths.push_back(demos.read(i).length());
  validate_scores_against(s, where, lengths, spec.K(), spec.M());
}

std::string concept_fingerprint(const ConceptSpec& spec) {
  nlohmann::json texts = nlohmann::json::array();
  for (const auto& c : spec.concepts) {
    nlohmann::json one = {c.description};
    for (const auto& p : c.paraphrases) one.push_back(p);
    texts.push_back(std::move(one));
  }
  return sha256_hex(texts.dump());
}

void check_scores_concepts(const Scores& s, const std::string& where, const ConceptSpec& spec,
                           const std::string& spec_path) {
  if (s.concepts_fingerprint.empty() || s.concepts_fingerprint == concept_fingerprint(spec)) return;
  fail(where, "concepts_fingerprint",
       "the scores were computed with another concept spec than " + spec_path +
           " (its texts or their order differ" + (s.concepts.empty() ? "" : "; they name " + s.concepts) +
           "): score again with this spec");
}

void write_scores(const std::string& path, const Scores& s) {
  validate_scores(s, path);
  AtomicFile out(path);
  {
    const auto lock = h5_lock();
    H5::Exception::dontPrint();
    try {
      H5::FileCreatPropList fcpl;
      H5Pset_obj_track_times(fcpl.getId(), 0);  // the root group's times
      H5::H5File f(out.temp_path(), H5F_ACC_TRUNC, fcpl);
      write_floats(f, "scores", s.scores);
      {
        hsize_t n = s.lengths.size();
        H5::DataSpace sp(1, &n);
        H5::DataSet ds = f.createDataSet("lengths", H5::PredType::STD_I32LE, sp, untimed());
        ds.write(s.lengths.data(), H5::PredType::NATIVE_INT32);
      }
      if (!s.image_embeddings.empty()) write_floats(f, "image_embeddings", s.image_embeddings);
      if (!s.text_embeddings.empty()) write_floats(f, "text_embeddings", s.text_embeddings);
      write_num_attr<int32_t>(f, "version", H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT32, Scores::kVersion);
      write_str_attr(f, "vlm", s.vlm);
      write_num_attr<double>(f, "logit_scale", H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE, s.logit_scale);
      write_str_attr(f, "demos", s.demos);
      write_str_attr(f, "concepts", s.concepts);
      if (!s.concepts_fingerprint.empty()) write_str_attr(f, "concepts_fingerprint", s.concepts_fingerprint);
      write_str_attr(f, "preset", s.preset);
      write_num_attr<int64_t>(f, "seed", H5::PredType::STD_I64LE, H5::PredType::NATIVE_INT64, s.seed);
      write_num_attr<int32_t>(f, "frame_stride", H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT32, s.frame_stride);
      f.close();
    } catch (const H5::Exception& e) {
      fail(path, "", "cannot write HDF5 (" + e.getDetailMsg() + ")");
    }
  }
  out.commit();
}

Scores read_scores(const std::string& path) {
  Scores s;
  {
    const auto lock = h5_lock();
    try {
      H5::H5File f = open_h5(path);
      if (!has_attr(f, "version")) fail(path, "version", "missing attribute (is this an infoground scores file?)");
      const double v = read_num_attr(f, "version", 0, path);
      if (v != Scores::kVersion) fail(path, "version", "expected " + std::to_string(Scores::kVersion));
      if (!has_link(f, "scores")) fail(path, "scores", "missing dataset");
      if (!has_link(f, "lengths")) fail(path, "lengths", "missing dataset");
      s.scores = read_floats(f, "scores", 4, path);
      s.lengths = read_ints(f, "lengths", path);
      if (has_link(f, "image_embeddings")) s.image_embeddings = read_floats(f, "image_embeddings", 3, path);
      if (has_link(f, "text_embeddings")) s.text_embeddings = read_floats(f, "text_embeddings", 3, path);
      // The string attributes' values live in global heap collections; a
      // corrupt one would make their read spin for ever (data/hdf5/global_heap_check.h).
      h5::check_global_heaps(f.getId(), path, "string attributes");
      s.vlm = read_str_attr(f, "vlm", "", path);
      s.logit_scale = read_num_attr(f, "logit_scale", 100.0, path);
      s.demos = read_str_attr(f, "demos", "", path);
      s.concepts = read_str_attr(f, "concepts", "", path);
      s.concepts_fingerprint = read_str_attr(f, "concepts_fingerprint", "", path);
      s.preset = read_str_attr(f, "preset", "", path);
      s.seed = static_cast<int64_t>(read_num_attr(f, "seed", -1, path));
      s.frame_stride = static_cast<int>(read_num_attr(f, "frame_stride", 1, path));
    } catch (const H5::Exception& e) {
      fail(path, "", "cannot read HDF5 (" + e.getDetailMsg() + ")");
    }
  }
  validate_scores(s, path);
  return s;
}

Scores import_precomputed_scores(const std::string& path, const DemoReader& demos, const ConceptSpec& spec) {
  std::vector<int64_t> T;  // actions per episode
  for (int64_t i = 0; i < demos.size(); ++i) T.push_back(demos.read(i).length());
  if (T.empty()) fail(demos.path(), "episodes", "the demo file has no episodes");
  const int64_t need = *std::max_element(T.begin(), T.end()) + 1;
  Scores s;
  Array<float> raw, img, txt;
  std::vector<int32_t> lengths;
  {
    const auto lock = h5_lock();
    try {
      H5::H5File f = open_h5(path);
      if (has_link(f, "scores")) {
        raw = read_floats(f, "scores", 4, path);
      } else if (has_link(f, "image_embeddings") && has_link(f, "text_embeddings")) {
        // f is computed below from the embeddings.
      } else {
        fail(path, "scores", "missing: expected a dataset 'scores' [N,K,M,T] or 'image_embeddings' [N,T,D] with "
                             "'text_embeddings' [K,M,D]");
      }
      if (has_link(f, "image_embeddings")) img = read_floats(f, "image_embeddings", 3, path);
      if (has_link(f, "text_embeddings")) txt = read_floats(f, "text_embeddings", 3, path);
      if (has_link(f, "lengths")) lengths = read_ints(f, "lengths", path);
      h5::check_global_heaps(f.getId(), path, "string attributes");
      s.vlm = read_str_attr(f, "vlm", "precomputed", path);
      s.logit_scale = read_num_attr(f, "logit_scale", 100.0, path);
      s.frame_stride = static_cast<int>(read_num_attr(f, "frame_stride", 1, path));
    } catch (const H5::Exception& e) {
      fail(path, "", "cannot read HDF5 (" + e.getDetailMsg() + ")");
    }
  }
  const int64_t N = static_cast<int64_t>(T.size()), K = spec.K(), M = spec.M();
  // Frames available in the file: axis 3 of scores, else axis 1 of the image embeddings.
  const int64_t Tf = raw.empty() ? img.dim(1) : raw.dim(3);
  if (!raw.empty() && (raw.dim(0) != N || raw.dim(1) != K || raw.dim(2) != M))
    fail(path, "scores", "shape " + dims_str(raw.shape) + " does not match [N=" + std::to_string(N) + ", K=" +
                             std::to_string(K) + ", M=" + std::to_string(M) + ", T] of the demos and concept spec");
  if (!img.empty() && (img.dim(0) != N || img.dim(1) != Tf))
    fail(path, "image_embeddings", "shape " + dims_str(img.shape) + " does not match [N=" + std::to_string(N) +
                                       ", T=" + std::to_string(Tf) + ", D]");
  if (!txt.empty() && (txt.dim(0) != K || txt.dim(1) != M || img.empty() || txt.dim(2) != img.dim(2)))
    fail(path, "text_embeddings", "shape " + dims_str(txt.shape) + " does not match [K=" + std::to_string(K) +
                                      ", M=" + std::to_string(M) + ", D] with D of image_embeddings");
  if (Tf < need)
    fail(path, "T", "the file has " + std::to_string(Tf) + " frames per trajectory, the longest demo needs " +
                        std::to_string(need));
  if (lengths.empty())
    for (int64_t t : T) lengths.push_back(static_cast<int32_t>(t + 1));
  if (static_cast<int64_t>(lengths.size()) != N)
    fail(path, "lengths", "has " + std::to_string(lengths.size()) + " entries, the demo file " + std::to_string(N));

  // Keep the Tmax = longest-trajectory invariant: drop any extra padding.
  s.scores = Array<float>({N, K, M, need}, 0.0f);
  s.lengths = lengths;
  for (int64_t i = 0; i < N; ++i)
    for (int64_t k = 0; k < K; ++k)
      for (int64_t m = 0; m < M; ++m) {
        float* dst = s.series(i, k, m);
        if (!raw.empty()) {
          std::copy_n(raw.data.data() + ((i * K + k) * M + m) * Tf, need, dst);
        } else {
          const int64_t D = img.dim(2);
          const float* q = txt.data.data() + (k * M + m) * D;
          for (int64_t t = 0; t < std::min<int64_t>(need, std::max<int32_t>(1, lengths[i])); ++t) {
            const float* e = img.data.data() + (i * Tf + t) * D;
            double dot = 0;
            for (int64_t d = 0; d < D; ++d) dot += double(e[d]) * q[d];
            dst[t] = static_cast<float>(dot);
          }
        }
      }
  if (!img.empty()) {
    const int64_t D = img.dim(2);
    s.image_embeddings = Array<float>({N, need, D}, 0.0f);
    for (int64_t i = 0; i < N; ++i)
      std::copy_n(img.data.data() + i * Tf * D, need * D, s.image_embeddings.data.data() + i * need * D);
    if (!txt.empty()) s.text_embeddings = txt;
  }
  s.demos = demos.path();
  validate_scores(s, path);
  validate_scores_against(s, path, T, K, M);
  return s;
}

}  // namespace ig
