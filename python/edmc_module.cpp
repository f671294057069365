// The Python module edmc._edmc (pybind11): the public C++ API (include/edmc/) with numpy arrays.
// python/edmc/__init__.py is the interface users see (docs/python.md); this file converts types,
// maps errors to Python exceptions and runs the long calls off the GIL.
//
// Long calls (encode, evaluate) run on a worker thread while the calling thread waits with the
// GIL released and, every 50 ms, takes it back to run Python's signal handlers: Ctrl-C (or any
// handler raising) cancels the codec through its Progress flag, the worker returns within a
// frame or a solver step, and the KeyboardInterrupt propagates.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <new>
#include <optional>
#include <thread>

#include "edmc/edmc.h"

namespace py = pybind11;
using namespace edmc::api;

namespace {

// A failed Status on its way to Python (translated to the exception class of its code).
struct ApiError {
  Status status;
};

PyObject* g_errors[7] = {};  // per ErrorCode; [0] is the base class edmc.Error

[[noreturn]] void Throw(const Status& s) { throw ApiError{s}; }

template <typename T>
T Unwrap(Result<T>&& r) {
  if (!r.ok()) Throw(r.status());
  return std::move(r).value();
}

void Check(const Status& s) {
  if (!s.ok()) Throw(s);
}

// fn(Progress*) -> Result<T> on a worker thread; see the file comment.
template <typename T, typename Fn>
T RunCancellable(Fn&& fn) {
  Progress progress;
  std::optional<Result<T>> result;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread worker;
  {
    py::gil_scoped_release nogil;
    worker = std::thread([&] {
      std::optional<Result<T>> r;
      try {
        r.emplace(fn(&progress));
      } catch (const std::bad_alloc&) {
        r.emplace(Status(ErrorCode::kInternal, "out of memory"));
      }
      std::lock_guard<std::mutex> lock(mutex);
      result = std::move(r);
      done = true;
      finished.notify_all();
    });
  }
  bool interrupted = false;
  for (;;) {
    {
      py::gil_scoped_release nogil;
      std::unique_lock<std::mutex> lock(mutex);
      if (finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
    }
    if (PyErr_CheckSignals() != 0) {  // a handler raised (KeyboardInterrupt): stop the codec
      interrupted = true;
      progress.Cancel();
      break;
    }
  }
  {
    py::gil_scoped_release nogil;
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  return Unwrap(std::move(*result));
}

// --- numpy <-> Frame

// Faces must be integers: a float array of indices is a caller's mistake (a mesh read into the
// wrong dtype), refused rather than truncated.
Frame ToFrame(const py::handle& vertices, const py::handle& faces, size_t t) {
  const std::string name = "frame " + std::to_string(t);
  const py::array faces_any = py::array::ensure(faces);
  if (faces_any && faces_any.size() > 0 && faces_any.dtype().kind() != 'i' && faces_any.dtype().kind() != 'u')
    Throw({ErrorCode::kBadInput, name + ": faces must be an integer array (got dtype " +
                                     py::str(faces_any.dtype()).cast<std::string>() + ")"});
  const auto v = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(vertices);
  const auto f = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(faces);
  if (!v || v.ndim() != 2 || v.shape(1) != 3) Throw({ErrorCode::kBadInput, name + ": vertices must be an (n, 3) float array"});
  if (!f || f.ndim() != 2 || f.shape(1) != 3) Throw({ErrorCode::kBadInput, name + ": faces must be an (m, 3) integer array"});
  Frame frame;
  frame.positions.assign(v.data(), v.data() + v.size());
  frame.faces.resize(size_t(f.size()));
  const int64_t* idx = f.data();
  for (size_t i = 0; i < frame.faces.size(); ++i) {
    if (idx[i] < 0 || idx[i] > int64_t(UINT32_MAX))
      Throw({ErrorCode::kBadInput, name + ": face " + std::to_string(i / 3) + ": index " + std::to_string(idx[i]) +
                                       " out of range (" + std::to_string(v.shape(0)) + " vertices)"});
    frame.faces[i] = uint32_t(idx[i]);
  }
  return frame;
}

// A list of (vertices, faces) pairs.
std::vector<Frame> ToFrames(const py::sequence& frames) {
  std::vector<Frame> out;
  for (size_t t = 0; t < frames.size(); ++t) {
    const py::sequence pair = frames[t].cast<py::sequence>();
    if (pair.size() < 2) Throw({ErrorCode::kBadInput, "frame " + std::to_string(t) + ": expected (vertices, faces)"});
    out.push_back(ToFrame(pair[0], pair[1], t));
  }
  return out;
}

py::tuple ToPython(const DecodedFrame& f) {
  const Frame& m = f.mesh;
  py::array_t<float> v({py::ssize_t(m.vertex_count()), py::ssize_t(3)});
  if (!m.positions.empty()) std::memcpy(v.mutable_data(), m.positions.data(), m.positions.size() * sizeof(float));
  // int32, as Open3D and DracoPy hold faces (a frame has far fewer than 2^31 vertices).
  py::array_t<int32_t> faces({py::ssize_t(m.face_count()), py::ssize_t(3)});
  int32_t* out = faces.mutable_data();
  for (size_t i = 0; i < m.faces.size(); ++i) out[i] = int32_t(m.faces[i]);
  return py::make_tuple(v, faces, std::string(1, char(f.facts.type)));
}

// --- options and reports

template <typename T>
void Take(py::dict& opts, const char* key, std::optional<T>* field) {
  if (!opts.contains(key)) return;
  py::object v = opts[key];
  PyDict_DelItemString(opts.ptr(), key);
  if (!v.is_none()) *field = v.cast<T>();
}

// Take removes every key it knows: one left over is a misspelt option.
void RejectUnknown(const py::dict& opts, const char* call) {
  if (!opts.empty())
    Throw({ErrorCode::kUsage, std::string("unknown ") + call + " option '" + py::str(opts.begin()->first).cast<std::string>() + "'"});
}

void Take(py::dict& opts, const char* key, bool* field) {
  std::optional<bool> v;
  Take(opts, key, &v);
  *field = v.value_or(false);
}

// Text options take any value as its str(): residual=0.0005 and refine=2 as the CLI reads them.
void Take(py::dict& opts, const char* key, std::optional<std::string>* field) {
  if (!opts.contains(key)) return;
  py::object v = opts[key];
  PyDict_DelItemString(opts.ptr(), key);
  if (!v.is_none()) *field = py::str(v).cast<std::string>();
}

// Every field of EncodeOptions, by its name (include/edmc/encode.h's list): nothing to add here
// for a new option.
EncodeOptions ToEncodeOptions(py::dict opts) {
  EncodeOptions o;
#define EDMC_TAKE_OPTION(type, name) Take(opts, #name, &o.name);
  EDMC_ENCODE_OPTIONS(EDMC_TAKE_OPTION)
#undef EDMC_TAKE_OPTION
  RejectUnknown(opts, "encode");
  return o;
}

py::list OptionTable() {
  py::list out;
  for (const EncodeOptionInfo& i : EncodeOptionTable()) {
    py::dict d;
    d["name"] = i.name;
    d["flag"] = i.flag;
    d["kind"] = i.kind;
    d["metavar"] = i.metavar;
    d["default"] = i.fallback;
    d["help"] = i.help;
    d["input"] = i.input;
    out.append(d);
  }
  return out;
}

EvalOptions ToEvalOptions(py::dict opts) {
  EvalOptions o;
  std::optional<int> samples, grid, threads;
  std::optional<bool> mpeg;
  std::optional<std::string> peak;
  Take(opts, "samples", &samples);
  Take(opts, "mpeg", &mpeg);
  Take(opts, "peak", &peak);
  Take(opts, "mpeg_grid", &grid);
  Take(opts, "threads", &threads);
  RejectUnknown(opts, "evaluate");
  o.samples = samples.value_or(o.samples);
  o.mpeg = mpeg.value_or(false);
  o.peak = peak.value_or(o.peak);
  o.mpeg_grid = grid.value_or(o.mpeg_grid);
  o.threads = threads.value_or(0);
  return o;
}

// The keys of `edmc eval --json` (app/cli/eval_report.cpp; tests/python checks they agree).
py::dict ToDict(const Evaluation& e) {
  py::dict d;
  d["frames"] = e.frames;
  d["source_vertices"] = e.source_vertices;
  d["bits"] = e.bits;
  d["bpvf"] = e.bpvf;
  d["diag"] = e.diag;
  d["rmse_seq"] = e.rmse_seq;
  d["rmse_seq_over_diag"] = e.rmse_seq_over_diag;
  d["hausdorff"] = e.hausdorff;
  d["hausdorff_over_diag"] = e.hausdorff_over_diag;
  if (e.mpeg) {
    d["peak"] = e.peak;
    d["grid_size"] = e.grid_size;
    d["d1_psnr"] = e.d1_psnr;
    d["d2_psnr"] = e.d2_psnr;
    d["d1_mse"] = e.d1_mse;
    d["d2_mse"] = e.d2_mse;
  }
  py::list frames;
  for (const FrameReport& f : e.per_frame) {
    py::dict r;
    r["frame"] = f.frame;
    r["type"] = std::string(1, f.type);
    r["bits"] = f.bits;
    r["vertices"] = f.vertices;
    r["decoded_vertices"] = f.decoded_vertices;
    r["rms_source_to_decoded"] = f.rms_source_to_decoded;
    r["rms_decoded_to_source"] = f.rms_decoded_to_source;
    r["rms_sym"] = f.rms_sym;
    r["hausdorff"] = f.hausdorff;
    if (e.mpeg) {
      r["source_points"] = f.source_points;
      r["decoded_points"] = f.decoded_points;
      r["d1_mse_source_to_decoded"] = f.d1_mse_source_to_decoded;
      r["d1_mse_decoded_to_source"] = f.d1_mse_decoded_to_source;
      r["d1_mse"] = f.d1_mse;
      r["d1_psnr"] = f.d1_psnr;
      r["d2_mse_source_to_decoded"] = f.d2_mse_source_to_decoded;
      r["d2_mse_decoded_to_source"] = f.d2_mse_decoded_to_source;
      r["d2_mse"] = f.d2_mse;
      r["d2_psnr"] = f.d2_psnr;
    }
    frames.append(r);
  }
  d["per_frame"] = frames;
  return d;
}

py::dict ToDict(const StreamInfo& i) {
  py::dict d;
  d["bytes"] = i.bytes;
  d["frames"] = i.frames;
  d["gofs"] = i.gofs;
  d["gof_size"] = i.gof_size;
  d["qp"] = i.qp;
  d["level"] = i.level;
  d["rt_coding"] = i.rt_coding;
  d["source_vertices"] = i.source_vertices;
  d["bpvf"] = i.bpvf;
  d["bbox_min"] = py::make_tuple(i.bbox_min[0], i.bbox_min[1], i.bbox_min[2]);
  d["bbox_max"] = py::make_tuple(i.bbox_max[0], i.bbox_max[1], i.bbox_max[2]);
  d["first_frame"] = i.first_frame;
  d["segment_frames"] = i.segment_frames;
  d["format"] = "1." + std::to_string(i.version_minor);
  py::list frames;
  for (const FrameFacts& f : i.frame_facts) {
    py::dict r;
    r["index"] = f.index;
    r["type"] = std::string(1, char(f.type));
    r["gof"] = f.gof;
    r["bits"] = f.bits;
    r["residual_bits"] = f.residual_bits;
    r["source_vertices"] = f.source_vertices;
    frames.append(r);
  }
  d["frame_table"] = frames;
  return d;
}

std::vector<uint8_t> ToBytes(const py::bytes& b) {
  const std::string_view s = b;
  return {s.begin(), s.end()};
}

// A stream opened once; Python's edmc.decode iterates its GoFs.
class PyDecoder {
 public:
  explicit PyDecoder(Decoder d) : d_(std::move(d)) {}
  static PyDecoder FromBytes(const py::bytes& b) {
    std::vector<uint8_t> bytes = ToBytes(b);
    py::gil_scoped_release nogil;
    return PyDecoder(Unwrap(Decoder::Open(std::move(bytes))));
  }
  static PyDecoder FromPath(const std::string& path) {
    py::gil_scoped_release nogil;
    return PyDecoder(Unwrap(Decoder::OpenFile(path)));
  }
  size_t gofs() const { return d_.gof_count(); }
  size_t frames() const { return d_.frame_count(); }
  py::dict info() const { return ToDict(d_.info()); }
  py::list DecodeGof(size_t g) const {
    Result<std::vector<DecodedFrame>> r = [&] {
      py::gil_scoped_release nogil;
      return d_.DecodeGof(g);
    }();
    py::list out;
    for (const DecodedFrame& f : Unwrap(std::move(r))) out.append(ToPython(f));
    return out;
  }

 private:
  Decoder d_;
};

void RegisterErrors(py::module_& m) {
  const char* names[7] = {"Error", "UsageError", "BadInputError", "CorruptStreamError", "OutputError", "CancelledError",
                          "InternalError"};
  PyObject* second[7] = {nullptr, PyExc_ValueError, PyExc_ValueError, PyExc_ValueError, PyExc_OSError, nullptr, nullptr};
  g_errors[0] = PyErr_NewException("edmc._edmc.Error", PyExc_RuntimeError, nullptr);
  m.attr("Error") = py::handle(g_errors[0]);
  for (int c = 1; c < 7; ++c) {
    PyObject* bases = second[c] ? PyTuple_Pack(2, g_errors[0], second[c]) : PyTuple_Pack(1, g_errors[0]);
    g_errors[c] = PyErr_NewException((std::string("edmc._edmc.") + names[c]).c_str(), bases, nullptr);
    Py_DECREF(bases);
    m.attr(names[c]) = py::handle(g_errors[c]);
  }
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ApiError& e) {
      const int c = int(e.status.code());
      PyErr_SetString(g_errors[c > 0 && c < 7 ? c : 6], e.status.message().c_str());
    }
  });
}

}  // namespace

PYBIND11_MODULE(_edmc, m) {
  m.doc() = "edmc's C++ API (use the edmc package: docs/python.md)";
  RegisterErrors(m);
  m.attr("__version__") = Version();

  m.def("encode_frames", [](const py::sequence& frames, py::dict opts) {
    std::vector<Frame> f = ToFrames(frames);
    EncodeOptions o = ToEncodeOptions(opts);
    Encoded e = RunCancellable<Encoded>([&](Progress* p) { return Encode(f, o, p); });
    return py::bytes(reinterpret_cast<const char*>(e.stream.data()), e.stream.size());
  });
  m.def("encode_options", &OptionTable);
  m.def("encode_path", [](const std::string& input, py::dict opts) {
    EncodeOptions o = ToEncodeOptions(opts);
    Encoded e = RunCancellable<Encoded>([&](Progress* p) { return EncodeSequence(input, o, "", false, p); });
    return py::bytes(reinterpret_cast<const char*>(e.stream.data()), e.stream.size());
  });

  py::class_<PyDecoder>(m, "Decoder")
      .def_static("from_bytes", &PyDecoder::FromBytes)
      .def_static("from_path", &PyDecoder::FromPath)
      .def_property_readonly("gofs", &PyDecoder::gofs)
      .def_property_readonly("frames", &PyDecoder::frames)
      .def("info", &PyDecoder::info)
      .def("decode_gof", &PyDecoder::DecodeGof);

  // source / decoded: "path" (str), "frames" (list of pairs) or "stream" (bytes; decoded only).
  m.def("evaluate", [](const py::object& source, const std::string& source_kind, const py::object& decoded,
                       const std::string& decoded_kind, py::dict opts) {
    const EvalOptions o = ToEvalOptions(opts);
    std::vector<Frame> src, dec;
    std::vector<uint8_t> stream;
    if (source_kind == "frames") src = ToFrames(source);
    if (decoded_kind == "frames") dec = ToFrames(decoded);
    if (decoded_kind == "stream") stream = ToBytes(decoded.cast<py::bytes>());
    const std::string src_path = source_kind == "path" ? source.cast<std::string>() : "";
    const std::string dec_path = decoded_kind == "path" ? decoded.cast<std::string>() : "";
    Evaluation e = RunCancellable<Evaluation>([&](Progress* p) -> Result<Evaluation> {
      if (decoded_kind == "stream")
        return source_kind == "path" ? EvaluateStream(src_path, stream, o, p) : EvaluateStream(src, stream, o, p);
      if (source_kind == "path")
        return decoded_kind == "path" ? Evaluate(src_path, dec_path, o, p) : Evaluate(src_path, dec, o, p);
      return decoded_kind == "path" ? Evaluate(src, dec_path, o, p) : Evaluate(src, dec, o, p);
    });
    return ToDict(e);
  });

  m.def("read_frames", [](const std::string& input) {
    std::vector<Frame> frames = [&] {
      py::gil_scoped_release nogil;
      return Unwrap(ReadFrames(input));
    }();
    py::list out;
    for (Frame& f : frames) out.append(ToPython(DecodedFrame{std::move(f), {}})[py::slice(0, 2, 1)]);
    return out;
  });
  m.def("write_frame", [](const std::string& path, const py::handle& vertices, const py::handle& faces, bool overwrite) {
    Check(WriteFrame(path, ToFrame(vertices, faces, 0), overwrite));
  });
  // edmc.export: the frames as `edmc decode --format` writes them (include/edmc/export_frames.h).
  m.def("export_frames", [](const py::sequence& frames, const std::string& folder, const std::string& format,
                            py::dict opts) {
    ExportOptions o;
    for (auto item : opts) {
      const std::string k = py::str(item.first);
      if (k == "draco_qp") o.draco_qp = item.second.cast<int>();
      else if (k == "draco_level") o.draco_level = item.second.cast<int>();
      else if (k == "glb_draco") o.glb_draco = item.second.cast<bool>();
      else if (k == "manifest") o.manifest = item.second.cast<bool>();
      else if (k == "fps") o.fps = item.second.cast<double>();
      else if (k == "first_index") o.first_index = item.second.cast<uint32_t>();
      else if (k == "overwrite") o.overwrite = item.second.cast<bool>();
      else throw py::type_error("edmc.export got an unexpected option '" + k + "'");
    }
    std::vector<Frame> f = ToFrames(frames);
    py::gil_scoped_release nogil;
    Check(ExportFrames(f, folder, format, o));
  });
}
