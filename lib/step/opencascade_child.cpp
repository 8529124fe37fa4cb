#include "step/opencascade_child.h"

#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>

// A sanitizer's runtime, when apart is built with one (scripts/sanitize.sh): its death callback
// is libFuzzer's, which would save the input as a finding from the child, though the parent
// refuses the file as it should.
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace apart {
namespace {

// A crash in the child is the child's end and nothing more: the default actions, not the
// handlers of a sanitizer or a fuzzer inherited from the parent.
void die_plainly() {
  for (int signal : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) std::signal(signal, SIG_DFL);
  if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(nullptr);
}

// The child's end: `work` then _exit, never returning into the parent's code (no destructors,
// no atexit handlers, no flush of stdio buffers the parent owns).
[[noreturn]] void run_child(const std::function<void()>& work) {
  die_plainly();
  try {
    work();
  } catch (...) {
    ::_exit(1);
  }
  ::_exit(0);
}

// The child's exit: its signal's name when one killed it.
std::optional<std::string> wait_for(pid_t child) {
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) return std::string(::strsignal(WTERMSIG(status)));
  return std::nullopt;
}

template <class T>
void put(std::FILE* out, const T& value) {
  std::fwrite(&value, sizeof value, 1, out);
}

template <class T>
bool get(std::FILE* in, T& value) {
  return std::fread(&value, sizeof value, 1, in) == 1;
}

// Stream, per shape: 'P', its index, the note's length and text, then per face in TopExp_Explorer order 0 (no triangulation)
// or 1, the deflection, the node and triangle counts, the nodes (x y z) and the triangles (three
// 1-based node indices); 'E' after the last shape. Both ends run on one machine: native layout.
void mesh_and_write(const std::vector<TopoDS_Shape>& shapes, const std::vector<size_t>& which, const Mesher& mesh_one, std::FILE* out) {
  for (size_t i : which) {
    put(out, 'P');
    put(out, static_cast<uint64_t>(i));
    std::fflush(out);  // the parent knows which shape a crash came on
    const std::string note = mesh_one(shapes[i]);
    put(out, static_cast<uint32_t>(note.size()));
    std::fwrite(note.data(), 1, note.size(), out);
    for (TopExp_Explorer f(shapes[i], TopAbs_FACE); f.More(); f.Next()) {
      TopLoc_Location location;
      const Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location);
      put(out, static_cast<uint8_t>(!mesh.IsNull()));
      if (mesh.IsNull()) continue;
      put(out, mesh->Deflection());
      put(out, static_cast<int32_t>(mesh->NbNodes()));
      put(out, static_cast<int32_t>(mesh->NbTriangles()));
      for (int n = 1; n <= mesh->NbNodes(); ++n) {
        const gp_Pnt p = mesh->Node(n);  // in the face's own frame, as the parent's face expects
        put(out, p.X()), put(out, p.Y()), put(out, p.Z());
      }
      for (int t = 1; t <= mesh->NbTriangles(); ++t) {
        int a, b, c;
        mesh->Triangle(t).Get(a, b, c);
        put(out, static_cast<int32_t>(a)), put(out, static_cast<int32_t>(b)), put(out, static_cast<int32_t>(c));
      }
    }
  }
  put(out, 'E');
  std::fflush(out);
}

// The parent's end: reads the stream into the faces. Returns the index of the shape the stream
// stopped in (`first` when it holds none, shapes.size() when it ended with 'E').
size_t read_and_attach(const std::vector<TopoDS_Shape>& shapes, std::FILE* in, std::vector<std::pair<size_t, std::string>>& notes,
                       size_t first) {
  BRep_Builder builder;
  size_t current = first;
  char tag = 0;
  while (get(in, tag)) {
    if (tag == 'E') return shapes.size();
    uint64_t index = 0;
    if (tag != 'P' || !get(in, index) || index >= shapes.size()) break;
    current = static_cast<size_t>(index);
    uint32_t length = 0;
    if (!get(in, length) || length > (1u << 20)) return current;
    std::string note(length, '\0');
    if (length && std::fread(note.data(), 1, length, in) != length) return current;
    if (!note.empty()) notes.emplace_back(current, std::move(note));
    for (TopExp_Explorer f(shapes[current], TopAbs_FACE); f.More(); f.Next()) {
      uint8_t present = 0;
      if (!get(in, present)) return current;
      if (!present) continue;
      double deflection = 0;
      int32_t nodes = 0, triangles = 0;
      if (!get(in, deflection) || !get(in, nodes) || !get(in, triangles) || nodes < 0 || triangles < 0) return current;
      Handle(Poly_Triangulation) mesh = new Poly_Triangulation(nodes, triangles, false);
      for (int32_t n = 1; n <= nodes; ++n) {
        double x, y, z;
        if (!get(in, x) || !get(in, y) || !get(in, z)) return current;
        mesh->SetNode(n, gp_Pnt(x, y, z));
      }
      for (int32_t t = 1; t <= triangles; ++t) {
        int32_t a, b, c;
        if (!get(in, a) || !get(in, b) || !get(in, c)) return current;
        mesh->SetTriangle(t, Poly_Triangle(a, b, c));
      }
      mesh->Deflection(deflection);
      builder.UpdateFace(TopoDS::Face(f.Current()), mesh);
    }
  }
  return current;
}

// A child that writes to a pipe: `write(out)` runs in it (then _exit); here, the pipe's read end
// (null when it could not be opened) and the child's pid. None when no pipe or no child could be made.
std::optional<std::pair<pid_t, std::FILE*>> child_writing(const std::function<void(std::FILE* out)>& write) {
  int ends[2];
  if (::pipe(ends) != 0) return std::nullopt;
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(ends[0]), ::close(ends[1]);
    return std::nullopt;
  }
  if (child == 0) {
    ::close(ends[0]);
    std::FILE* out = ::fdopen(ends[1], "wb");
    if (!out) ::_exit(1);
    run_child([&] { write(out); });
  }
  ::close(ends[1]);
  std::FILE* in = ::fdopen(ends[0], "rb");
  if (!in) ::close(ends[0]);
  return std::pair{child, in};
}

// Reads every child's stream to its end into its `stream`, whichever writes (a child blocks on
// a full pipe: read one after the other, the second would wait for the first).
template <class Child>
void read_all(std::vector<Child>& children) {
  std::vector<pollfd> fds;
  for (Child& c : children) fds.push_back({c.in ? ::fileno(c.in) : -1, POLLIN, 0});
  char buffer[1 << 16];
  size_t open = 0;
  for (const pollfd& f : fds) open += f.fd >= 0;
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (size_t k = 0; k < fds.size(); ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t got = ::read(fds[k].fd, buffer, sizeof buffer);
      if (got > 0) {
        children[k].stream.append(buffer, static_cast<size_t>(got));
      } else if (got == 0 || errno != EINTR) {
        fds[k].fd = -1, --open;
      }
    }
  }
  for (Child& c : children)
    if (c.in) std::fclose(c.in), c.in = nullptr;
}

}  // namespace

std::optional<std::string> crash_in_a_child(const std::function<void()>& work) {
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return std::nullopt;  // no child to spare: the caller's own run goes ahead
  if (child == 0) run_child(work);
  return wait_for(child);
}

ChildAnswer answer_of_a_child(const std::function<std::string(const std::function<void(char)>& stage)>& work) {
  ChildAnswer outcome;
  // Stream: 'S' and a stage byte, flushed as each is said; 'A', the answer's length and bytes.
  const auto child = child_writing([&](std::FILE* out) {
    const std::string answer = work([&](char stage) {
      put(out, 'S'), put(out, stage);
      std::fflush(out);
    });
    put(out, 'A'), put(out, static_cast<uint64_t>(answer.size()));
    std::fwrite(answer.data(), 1, answer.size(), out);
    std::fflush(out);
  });
  if (!child) return outcome;
  outcome.isolated = true;
  if (std::FILE* in = child->second) {
    for (char tag = 0; get(in, tag);) {
      if (tag == 'S' && get(in, outcome.last_stage)) continue;
      uint64_t length = 0;
      if (tag != 'A' || !get(in, length)) break;
      std::string answer(static_cast<size_t>(length), '\0');
      if (std::fread(answer.data(), 1, answer.size(), in) == answer.size()) outcome.text = std::move(answer);
      break;
    }
    std::fclose(in);
  }
  if (const std::optional<std::string> signal = wait_for(child->first)) {
    outcome.signal = *signal;
    outcome.text.reset();
  }
  return outcome;
}

// Two children mesh at once (the shapes dealt out by faces, the most first, to the child with
// fewer), so that tessellation takes both cores; one where there is one shape. The parent reads
// both streams as they come (poll), then attaches them in shape order.
ChildMeshing mesh_in_a_child(const std::vector<TopoDS_Shape>& shapes, const Mesher& mesh_one) {
  ChildMeshing outcome;
  const size_t children = shapes.size() > 1 ? 2 : 1;
  std::vector<std::vector<size_t>> dealt(children);
  {
    std::vector<std::pair<size_t, size_t>> by_faces;  // (faces, shape)
    for (size_t i = 0; i < shapes.size(); ++i) {
      size_t faces = 0;
      for (TopExp_Explorer f(shapes[i], TopAbs_FACE); f.More(); f.Next()) ++faces;
      by_faces.emplace_back(faces, i);
    }
    std::stable_sort(by_faces.begin(), by_faces.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<size_t> load(children, 0);
    for (const auto& [faces, i] : by_faces) {
      const size_t to = static_cast<size_t>(std::min_element(load.begin(), load.end()) - load.begin());
      dealt[to].push_back(i), load[to] += faces + 1;
    }
    for (auto& d : dealt) std::sort(d.begin(), d.end());
  }
  struct Child {
    pid_t pid;
    std::FILE* in;
    std::string stream;
  };
  std::vector<Child> running;
  for (size_t k = 0; k < children; ++k) {
    const auto child = child_writing([&](std::FILE* out) { mesh_and_write(shapes, dealt[k], mesh_one, out); });
    if (!child) {
      for (Child& c : running) {
        ::kill(c.pid, SIGKILL), wait_for(c.pid);
        if (c.in) std::fclose(c.in);
      }
      return outcome;  // no child to spare: the caller meshes here
    }
    running.push_back({child->first, child->second, {}});
  }
  outcome.isolated = true;
  read_all(running);
  std::vector<std::optional<std::string>> signals;
  for (Child& c : running) signals.push_back(wait_for(c.pid));
  for (size_t k = 0; k < running.size(); ++k) {
    if (dealt[k].empty()) continue;
    size_t stopped = dealt[k].front();
    if (std::FILE* in = ::fmemopen(running[k].stream.data(), running[k].stream.size(), "rb")) {
      stopped = running[k].stream.empty() ? stopped : read_and_attach(shapes, in, outcome.notes, dealt[k].front());
      std::fclose(in);
    }
    if (signals[k]) {
      if (stopped < shapes.size() && (!outcome.crashed_on || stopped < *outcome.crashed_on)) outcome.crashed_on = stopped, outcome.signal = *signals[k];
      if (outcome.signal.empty()) outcome.signal = *signals[k];
    } else if (stopped < shapes.size()) {
      // The child failed without a signal (an exception out of the mesher): mesh the rest of its
      // shapes here, as without a child, so that the same exception reaches the caller.
      for (size_t i : dealt[k])
        if (i >= stopped)
          if (std::string note = mesh_one(shapes[i]); !note.empty()) outcome.notes.emplace_back(i, std::move(note));
    }
  }
  std::stable_sort(outcome.notes.begin(), outcome.notes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return outcome;
}

}  // namespace apart
