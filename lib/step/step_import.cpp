#include "step/step_import.h"

#include "step/brep_healing.h"
#include "step/opencascade_child.h"

#include "model/step_code_page.h"

#include "core/error.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <Standard_Version.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Interface_InterfaceModel.hxx>
#include <TCollection_HAsciiString.hxx>
#include <XSControl_Reader.hxx>
#include <XSControl_WorkSession.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <gp_Ax3.hxx>
#include <gp_Cylinder.hxx>
#include <STEPCAFControl_ExternFile.hxx>
#include <Interface_Static.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <StepBasic_DocumentFile.hxx>
#include <TDF_ChildIterator.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <BinXCAFDrivers.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <functional>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <optional>
#include <set>

namespace apart {

// Tessellation points land on a grid of 10^-9 model units (a picometre in millimetres), two
// orders below OpenCASCADE's own confusion tolerance (1e-7): as shortest decimals a point's
// coordinates had up to 17 digits each and no common denominator a machine number holds, so
// every exact test ran on rationals; on the grid, a part up to 9 m across has integer
// coordinates below 2^53 and the exact predicates run on doubles (the self-intersection check
// of the starter motor at 0.1 mm: 1.8 s -> 0.05 s). The files import-step writes read as the same points.
constexpr unsigned kGridPlaces = 9;
namespace {

// OpenCASCADE reports through its default messenger, whose printer writes to stdout (a syntax
// error in a STEP file comes out there, in colour, and breaks `--json`). While apart reads a
// file its messages go here instead, all of them: the reader's check lists ("**** ERR StepFile :
// Incorrect Syntax ...") come at any gravity, so the error apart raises looks at their text.
class CollectingPrinter : public Message_Printer {
 public:
  std::vector<std::string> lines;

 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity) const override {
    const_cast<CollectingPrinter*>(this)->lines.push_back(text.ToCString());
  }
};

// Swaps the default messenger's printers for a collecting one for its lifetime. OpenCASCADE's
// messenger is global: reads are serialised.
class QuietOpenCascade {
 public:
  QuietOpenCascade() : lock_(mutex()), printer_(new CollectingPrinter) {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    saved_ = messenger->Printers();
    messenger->ChangePrinters().Clear();
    messenger->AddPrinter(printer_);
  }
  ~QuietOpenCascade() {
    const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
    messenger->ChangePrinters().Clear();
    for (Message_SequenceOfPrinters::Iterator it(saved_); it.More(); it.Next()) messenger->AddPrinter(it.Value());
  }
  const std::vector<std::string>& lines() const { return printer_->lines; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  Handle(CollectingPrinter) printer_;
  Message_SequenceOfPrinters saved_;
};

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  TCollection_AsciiString ascii(name->Get());
  return ascii.ToCString();
}

// UTF-8 for U+0080..U+00FF (lead byte C2 or C3): what bytes of a local code page become when
// read as the standard's UTF-8 (MG17's GB2312 "Φ" arrives as "¦µ"); also a real "ü".
bool latin_looking(const std::string& name) {
  return std::any_of(name.begin(), name.end(), [](char c) { return c == '\xC2' || c == '\xC3'; });
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", seconds);
  return buffer;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Whether the file names other files its parts are in (STEP's DOCUMENT_FILE references).
bool references_part_files(STEPCAFControl_Reader& reader) {
  Handle(Interface_InterfaceModel) model = reader.ChangeReader().WS()->Model();
  if (model.IsNull()) return false;
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i)
    if (model->Value(i)->IsKind(STANDARD_TYPE(StepBasic_DocumentFile))) return true;
  return false;
}

// The part files a read STEP model names: its DOCUMENT_FILE entities' ids (file names).
std::vector<std::string> part_file_names(const Handle(Interface_InterfaceModel)& model) {
  std::vector<std::string> out;
  if (model.IsNull()) return out;
  for (Standard_Integer i = 1; i <= model->NbEntities(); ++i) {
    Handle(StepBasic_DocumentFile) file = Handle(StepBasic_DocumentFile)::DownCast(model->Value(i));
    if (file.IsNull() || file->Id().IsNull()) continue;
    const std::string name = file->Id()->ToCString();
    if (!name.empty() && std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

// Before OpenCASCADE follows the part files (it recurses without end on two files naming each
// other, and opens whatever a name says), apart follows them itself (issue 34): every part file
// resolves inside the main file's folder, is a regular file (no FIFO, device or folder), and no
// file is named on its own chain (a cycle, the main file included, is an error naming the chain).
// Missing files are left to OpenCASCADE's report (listed with the others it could not read).
void check_part_files(const std::filesystem::path& file, const std::vector<std::string>& names, const std::filesystem::path& root,
                      std::vector<std::string>& chain, size_t& opened) {
  namespace fs = std::filesystem;
  for (const std::string& name : names) {
    const fs::path resolved = fs::weakly_canonical(file.parent_path() / name);
    const std::string shown = chain.back() + " -> " + name;
    const auto [root_end, at] = std::mismatch(root.begin(), root.end(), resolved.begin(), resolved.end());
    if (root_end != root.end())
      throw_input_error(chain.front(), 0, "a part file is outside the STEP file's folder: " + shown + " (" + resolved.string() +
                                              "); copy it into " + root.string() + " and name it from there");
    std::error_code error;
    const fs::file_status status = fs::status(resolved, error);
    if (error || !fs::exists(status)) continue;  // OpenCASCADE names what is missing
    if (!fs::is_regular_file(status)) throw_input_error(chain.front(), 0, "a part file is not a regular file: " + shown);
    if (std::find(chain.begin(), chain.end(), resolved.string()) != chain.end() || resolved == fs::weakly_canonical(chain.front()))
      throw_input_error(chain.front(), 0, "its part files name each other in a cycle: " + shown);
    if (++opened > 10000) throw_input_error(chain.front(), 0, "more than 10,000 part files");
    STEPCAFControl_Reader reader;
    if (reader.ReadFile(resolved.string().c_str()) != IFSelect_RetDone) continue;  // OpenCASCADE reports it
    chain.push_back(resolved.string());
    check_part_files(resolved, part_file_names(reader.ChangeReader().WS()->Model()), root, chain, opened);
    chain.pop_back();
  }
}

class Importer {
 public:
  Importer(const std::string& path, const StepImportOptions& options) : path_(path), options_(options) {}

  // OpenCASCADE keeps the code page in a process-wide setting: set for every import (after the
  // reader's constructor has registered it), so that one import's does not reach the next.
  void set_code_page() const {
    const std::optional<std::string> page = opencascade_code_page(options_.code_page);
    if (!page) throw_input_error(path_, 0, "unknown code page '" + options_.code_page + "' (known: " + step_code_page_names() + ")");
    if (!Interface_Static::SetCVal("read.step.codepage", page->c_str()))
      throw std::logic_error("OpenCASCADE refused the code page " + *page);
  }

  // What the reader's messages say is corrupt in the file, and the entities it failed on as the
  // file labels them (#30), where it can; empty when nothing is.
  static std::string corruption(const std::vector<std::string>& lines, STEPCAFControl_Reader& reader) {
    std::string syntax;
    for (const std::string& line : lines) {
      if (line.find("ERR") == std::string::npos) continue;
      std::string trimmed = line;
      for (char c : {'*', ' '})
        while (!trimmed.empty() && (trimmed.front() == c || trimmed.front() == ' ')) trimmed.erase(trimmed.begin());
      while (!trimmed.empty() && (trimmed.back() == '*' || trimmed.back() == ' ')) trimmed.pop_back();
      syntax += (syntax.empty() ? "" : "; ") + trimmed;
    }
    if (syntax.empty()) return "";
    std::string entities;
    Handle(Interface_InterfaceModel) model = reader.ChangeReader().WS()->Model();
    Interface_CheckIterator checks = reader.ChangeReader().WS()->ModelCheckList();
    size_t named = 0;
    for (checks.Start(); checks.More() && named < 5; checks.Next()) {
      const Handle(Interface_Check)& check = checks.Value();
      if (check.IsNull() || check->NbFails() == 0 || checks.Number() <= 0 || model.IsNull()) continue;
      Handle(TCollection_HAsciiString) label = model->StringLabel(model->Value(checks.Number()));
      entities += std::string(named++ ? ", " : "") + (label.IsNull() ? "?" : label->ToCString()) + " (" + check->CFail(1) + ")";
    }
    return syntax + (entities.empty() ? "" : "; at " + entities);
  }

  // The common case read once (issue 37: the parser and the translation ran twice, in the guard's
  // child and again here): the child reads and translates, and hands the document back in
  // OpenCASCADE's binary format (BinXCAF), which loads here in a few hundredths of a second; this
  // process never parses the file. False where the long way must go: parts in files of their
  // own (read beside the file, read_here), or a child that could not answer.
  bool read_in_a_child(Handle(TDocStd_Document)& doc) {
    const Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
    static std::once_flag binary_format;
    std::call_once(binary_format, [&] { BinXCAFDrivers::DefineFormat(app); });
    STEPCAFControl_Reader reader;  // its constructor registers the code page's setting
    reader.SetNameMode(true);
    set_code_page();  // read when the model is made, in ReadFile
    QuietOpenCascade quiet;  // the child collects into its copy
    const ChildAnswer answer = answer_of_a_child([&](const std::function<void(char)>& stage) -> std::string {
      const IFSelect_ReturnStatus read = reader.ReadFile(path_.c_str());
      if (const std::string corrupt = corruption(quiet.lines(), reader); !corrupt.empty()) return "E" + corrupt;
      if (read != IFSelect_RetDone) return "R";
      if (references_part_files(reader)) return "F";
      stage('t');
      Handle(TDocStd_Document) translated;
      app->NewDocument("BinXCAF", translated);
      if (!reader.Transfer(translated)) return "T";
      std::ostringstream bytes;
      if (app->SaveAs(translated, bytes) != PCDM_SS_OK) return "F";
      return "D" + bytes.str();
    });
    if (!answer.signal.empty()) refuse_a_crash(answer.signal, answer.last_stage == 't' ? "translating" : "reading");
    if (!answer.text || answer.text->empty()) return false;
    switch ((*answer.text)[0]) {
      case 'E': throw_input_error(path_, 0, "the STEP file is corrupt: " + answer.text->substr(1));
      case 'R': throw_input_error(path_, 0, "cannot read STEP file");
      case 'T': throw_input_error(path_, 0, "cannot transfer STEP file into an assembly");
      case 'D': {
        std::istringstream in(answer.text->substr(1));
        return app->Open(in, doc) == PCDM_RS_OK;
      }
      default: return false;
    }
  }

  // The long way: the guard's child reads, then this process; the same for the translation.
  void read_here(Handle(TDocStd_Document)& doc) {
    XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
    STEPCAFControl_Reader reader;
    reader.SetNameMode(true);
    set_code_page();  // read when the model is made, in ReadFile
    QuietOpenCascade quiet;
    // The reader's own check of the parsed entities dereferences them too (an edge loop whose
    // oriented edge is itself recursed until the stack overflowed: found by fuzz_step).
    refuse_a_crash(crash_in_a_child([&] { reader.ReadFile(path_.c_str()); }), "reading");
    const IFSelect_ReturnStatus read = reader.ReadFile(path_.c_str());
    // A syntax error in one entity line: OpenCASCADE skips the entity and reads on, so a corrupt
    // file would give a plan for what is left. Refuse it, naming what was wrong.
    if (const std::string corrupt = corruption(quiet.lines(), reader); !corrupt.empty())
      throw_input_error(path_, 0, "the STEP file is corrupt: " + corrupt);
    if (read != IFSelect_RetDone) throw_input_error(path_, 0, "cannot read STEP file");
    if (references_part_files(reader)) {
      {
        const std::filesystem::path main = std::filesystem::weakly_canonical(std::filesystem::absolute(path_));
        std::vector<std::string> chain{main.string()};
        size_t opened = 0;
        check_part_files(main, part_file_names(reader.ChangeReader().WS()->Model()), main.parent_path(), chain, opened);
      }
      // Parts in files of their own (DOCUMENT_FILE references): Perform looks for them beside
      // this file (ReadFile and Transfer would look in the working directory).
      STEPCAFControl_Reader whole;
      whole.SetNameMode(true);
      set_code_page();
      const std::string absolute = std::filesystem::absolute(path_).string();  // a relative one misleads it
      refuse_a_crash(crash_in_a_child([&] { whole.Perform(absolute.c_str(), doc); }), "translating");
      const bool transferred = whole.Perform(absolute.c_str(), doc);
      std::vector<std::string> missing;
      for (auto it = whole.ExternFiles().cbegin(); it != whole.ExternFiles().cend(); ++it)
        if (it->IsNull() || (*it)->GetLoadStatus() != IFSelect_RetDone)
          missing.push_back(it->IsNull() || (*it)->GetName().IsNull() ? "?" : (*it)->GetName()->ToCString());
      std::sort(missing.begin(), missing.end());
      if (!missing.empty()) {
        std::string names;
        for (const std::string& m : missing) names += (names.empty() ? "" : ", ") + m;
        throw_input_error(path_, 0, "its parts are in files of their own, and " + std::to_string(missing.size()) +
                                        " could not be read beside it: " + names + " (copy them into " +
                                        std::filesystem::absolute(path_).parent_path().string() + "/)");
      }
      if (!transferred) throw_input_error(path_, 0, "cannot transfer STEP file into an assembly");
    } else {
      refuse_a_crash(crash_in_a_child([&] { reader.Transfer(doc); }), "translating");
      if (!reader.Transfer(doc)) throw_input_error(path_, 0, "cannot transfer STEP file into an assembly");
    }
  }

  Assembly run(StepImportReport& report) {
    auto start = std::chrono::steady_clock::now();
    Handle(TDocStd_Document) doc;
    if (!read_in_a_child(doc)) read_here(doc);
    report.read_seconds = seconds_since(start);
    options_.report.message("step", "read " + seconds_text(report.read_seconds));

    shapes_ = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_LabelSequence roots;
    shapes_->GetFreeShapes(roots);
    start = std::chrono::steady_clock::now();
    mesh_products_in_a_child(roots);
    for (int i = 1; i <= roots.Length(); ++i) visit(roots.Value(i), TopLoc_Location(), "", nullptr);
    finish_directions();
    for (const std::string& wanted : options_.keep_together)
      if (!kept_.count(wanted)) {
        std::string known;
        for (const auto& [product, count] : sub_occurrences_) known += (known.empty() ? "" : ", ") + product;
        throw_input_error(path_, 0, "keep_together: no subassembly '" + wanted + "' in this STEP file (" +
                                        (known.empty() ? std::string("it has none") : "its subassemblies: " + known) +
                                        "; a product name keeps every instance, Name-N one)");
      }
    report.tessellate_seconds = seconds_since(start);
    if (assembly_.parts.empty()) throw_input_error(path_, 0, "STEP file holds no solids");
    report.products = meshed_.size();
    report.instances = assembly_.parts.size();
    for (const Part& p : assembly_.parts) report.triangles += p.triangle_count();
    options_.report.message("step", "tessellated " + seconds_text(report.tessellate_seconds));
    if (options_.code_page == "utf8")
      for (const Part& p : assembly_.parts)
        if (latin_looking(p.name)) {
          options_.report.message("step", "names with characters of the Latin-1 range, as in '" + p.name +
                                              "': if they read wrong, they are in a local code page; give `codepage` (gb, sjis, cp1252, ...)");
          break;
        }
    assembly_.source = path_;
    assembly_.units = "mm";
    assembly_.chord_error = chord_error_;
    options_.report.message("step", "largest chord error of the tessellation " + std::to_string(chord_error_) + " mm");
    place_geometry(assembly_);
    return std::move(assembly_);
  }

 private:
  // `named`: the nearest enclosing assembly's product name that says something, for leaves
  // whose own name does not (KiCad names every leaf SOLID or COMPOUND, the footprint is the parent).
  // `unit`: the part a kept-together subassembly above collects its leaves into (else none).
  // A subassembly instance is named "Product-N" (N counting that product's instances); the root
  // (no enclosing assembly) is none.
  void visit(const TDF_Label& label, const TopLoc_Location& location, const std::string& named, Part* unit, bool root = true) {
    TDF_Label referred = label;
    TopLoc_Location here = location;
    if (XCAFDoc_ShapeTool::IsReference(label)) {
      XCAFDoc_ShapeTool::GetReferredShape(label, referred);
      here = location * XCAFDoc_ShapeTool::GetLocation(label);
    }
    if (XCAFDoc_ShapeTool::IsAssembly(referred)) {
      const std::string own = label_name(referred);
      std::string instance;
      if (!root && !generic_name(own)) instance = own + "-" + std::to_string(++sub_occurrences_[own]);
      std::optional<Part> kept;  // this subassembly as one rigid part
      if (!unit && !instance.empty()) {
        for (const std::string& name : {own, instance})
          if (std::find(options_.keep_together.begin(), options_.keep_together.end(), name) != options_.keep_together.end()) {
            kept_.insert(name);
            if (!kept) kept.emplace().name = instance;
          }
      }
      const size_t first_part = assembly_.parts.size();
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(referred, components);
      for (int i = 1; i <= components.Length(); ++i)
        visit(components.Value(i), here, generic_name(own) ? named : own, kept ? &*kept : unit, false);
      if (kept && !kept->solids.empty()) assembly_.parts.push_back(std::move(*kept));
      if (!instance.empty() && !unit) {
        std::vector<std::string> parts;
        for (size_t p = first_part; p < assembly_.parts.size(); ++p) parts.push_back(assembly_.parts[p].name);
        if (!parts.empty()) assembly_.step_subassemblies.push_back({instance, std::move(parts)});
      }
      return;
    }
    add_instance(referred, here, named, unit);
  }

  // Names exporters give products that carry no meaning of their own.
  static bool generic_name(const std::string& name) {
    std::string lower;
    for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return lower.empty() || lower == "solid" || lower == "compound" || lower == "shell" || lower == "body" || lower == "part" ||
           lower.rfind("open cascade step translator", 0) == 0;
  }

  // The reading and the translation run first in a forked child (step/opencascade_child.h), then
  // here as well (twice their time: small beside the tessellation); the mesher runs only in a
  // child, its triangulations come back. A child killed by a signal refuses the file.
  void refuse_a_crash(const std::optional<std::string>& signal, const std::string& doing, const std::string& product = "") {
    if (signal)
      throw_input_error(path_, 0, "OpenCASCADE crashed " + doing + " this STEP file" + (product.empty() ? "" : " (product '" + product + "')") +
                                      " (" + *signal + "): an entity is malformed in a way it does not check; the file is refused");
  }

  // Every product a leaf instance refers to, once, in the order visit() meets them.
  void collect_products(const TDF_Label& label, std::vector<TDF_Label>& out, std::set<std::string>& seen) const {
    TDF_Label referred = label;
    if (XCAFDoc_ShapeTool::IsReference(label)) XCAFDoc_ShapeTool::GetReferredShape(label, referred);
    if (XCAFDoc_ShapeTool::IsAssembly(referred)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(referred, components);
      for (int i = 1; i <= components.Length(); ++i) collect_products(components.Value(i), out, seen);
    } else if (seen.insert(product_key(referred)).second) {
      out.push_back(referred);
    }
  }

  // All products tessellated in a child, with the options product_solids() used to give the
  // mesher here; a crash refuses the file naming the product.
  void mesh_products_in_a_child(const TDF_LabelSequence& roots) {
    std::vector<TDF_Label> products;
    std::set<std::string> seen;
    for (int i = 1; i <= roots.Length(); ++i) collect_products(roots.Value(i), products, seen);
    std::vector<TopoDS_Shape> shapes;
    for (const TDF_Label& product : products) shapes.push_back(XCAFDoc_ShapeTool::GetShape(product));
    const ChildMeshing meshing = mesh_in_a_child(shapes, [&](const TopoDS_Shape& shape) { return mesh_product(shape); });
    if (!meshing.signal.empty())
      refuse_a_crash(meshing.signal, "tessellating", meshing.crashed_on ? label_name(products[*meshing.crashed_on]) : "");
    meshed_in_a_child_ = meshing.isolated;
    for (const auto& [index, note] : meshing.notes) options_.report.message("step", "product '" + label_name(products[index]) + "': " + note);
    for (const TDF_Label& product : products) heal_if_open(product);
  }

  static size_t untriangulated_faces(const TopoDS_Shape& shape) {
    size_t count = 0;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
      TopLoc_Location location;
      count += BRep_Tool::Triangulation(TopoDS::Face(f.Current()), location).IsNull();
    }
    return count;
  }

  static size_t faces_outside_solids(const TopoDS_Shape& shape) {
    size_t count = 0;
    for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SOLID); f.More(); f.Next()) ++count;
    return count;
  }

  // A product whose B-rep would not tessellate to closed solids (faces outside any solid, edges
  // on one face only, faces the mesher left empty) is healed (brep_healing.h) and meshed again;
  // the healing runs in a child first, as the reader does. What is still no solid is said.
  void heal_if_open(const TDF_Label& product) {
    TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(product);
    // (Without a child the products are meshed later, one by one: no face is empty yet.)
    const size_t loose = faces_outside_solids(shape), open = free_edges(shape),
                 empty = meshed_in_a_child_ ? untriangulated_faces(shape) : 0;
    if (loose == 0 && open == 0 && empty == 0) return;
    const std::string name = label_name(product);
    refuse_a_crash(crash_in_a_child([&] {
                     TopoDS_Shape copy = BRepBuilderAPI_Copy(shape).Shape();
                     heal_brep(copy);
                     BRepMesh_IncrementalMesh(copy, options_.linear_deflection, false, options_.angular_deflection, false);
                   }),
                   "healing", name);
    // On a copy: the product's own faces keep their triangulations in case healing does not help.
    TopoDS_Shape healed = BRepBuilderAPI_Copy(shape).Shape();
    const BrepHealing healing = heal_brep(healed);
    if (meshed_in_a_child_) {
      const ChildMeshing meshing = mesh_in_a_child({healed}, [&](const TopoDS_Shape& s) { return mesh_product(s); });
      if (!meshing.signal.empty()) refuse_a_crash(meshing.signal, "tessellating", name);
    } else {
      mesh_product(healed);
    }
    const size_t loose_after = faces_outside_solids(healed), empty_after = meshed_in_a_child_ ? untriangulated_faces(healed) : 0;
    std::string said = "the B-rep has " + std::to_string(loose) + " faces outside solids, " + std::to_string(open) +
                       " edges on one face only, " + std::to_string(empty) + " faces the mesher left empty";
    for (const std::string& step : healing.steps) said += "; " + step;
    const bool better = loose_after + healing.free_edges_after + empty_after < loose + open + empty;
    if (!better) {
      options_.report.message("step", "product '" + name + "': " + said + "; healing closed none of it: kept as read");
      return;
    }
    said += "; now " + std::to_string(healing.solids_after) + " solid" + (healing.solids_after == 1 ? "" : "s") + ", " +
            std::to_string(healing.free_edges_after) + " edges on one face only, " + std::to_string(empty_after) + " faces empty";
    if (loose_after > 0) said += "; " + std::to_string(loose_after) + " faces bound no solid and are left out";
    options_.report.message("step", "product '" + name + "': " + said);
    healed_[product_key(product)] = healed;
  }

  // OpenCASCADE's mesher leaves a face it fails on without a triangulation, and the solid open
  // (the chamfer cone of an M2 screw head, at 0.5 rad: the MiniSB ADXL mount's two screws). Such
  // a shape is meshed again with the angular tolerance doubled, up to twice: the mesher keeps the
  // faces it meshed and their edges, so the face it fills in meets them. Returns what it did.
  std::string mesh_product(const TopoDS_Shape& shape) const {
    auto untriangulated = [&] { return untriangulated_faces(shape); };
    double angular = options_.angular_deflection;
    BRepMesh_IncrementalMesh(shape, options_.linear_deflection, false, angular, false);
    const size_t first = untriangulated();
    size_t left = first;
    for (int retry = 0; retry < 2 && left > 0; ++retry) {
      angular *= 2;
      BRepMesh_IncrementalMesh(shape, options_.linear_deflection, false, angular, false);
      left = untriangulated();
    }
    if (first == 0) return "";
    const auto rad = [](double a) {
      char t[24];
      std::snprintf(t, sizeof t, "%g rad", a);
      return std::string(t);
    };
    return "the mesher left " + std::to_string(first) + " face" + (first == 1 ? "" : "s") + " untriangulated at " +
           rad(options_.angular_deflection) + "; " +
           (left == 0 ? "meshed again at " + rad(angular) + ", closed" : std::to_string(left) + " still untriangulated at " + rad(angular));
  }

  // Solids of a product in its own frame, tessellated once per product.
  const std::vector<std::vector<std::array<gp_Pnt, 3>>>& product_solids(const TDF_Label& product) {
    auto found = meshed_.find(product_key(product));
    if (found != meshed_.end()) return found->second;
    const auto healed = healed_.find(product_key(product));
    TopoDS_Shape shape = healed != healed_.end() ? healed->second : XCAFDoc_ShapeTool::GetShape(product);
    if (!meshed_in_a_child_ && healed == healed_.end()) {
      const std::string note = mesh_product(shape);
      if (!note.empty()) options_.report.message("step", "product '" + label_name(product) + "': " + note);
    }
    std::vector<std::vector<std::array<gp_Pnt, 3>>> solids;
    for (TopExp_Explorer solid(shape, TopAbs_SOLID); solid.More(); solid.Next()) {
      std::vector<std::array<gp_Pnt, 3>> triangles;
      for (TopExp_Explorer f(solid.Current(), TopAbs_FACE); f.More(); f.Next()) {
        const TopoDS_Face& face = TopoDS::Face(f.Current());
        TopLoc_Location face_location;
        Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, face_location);
        if (mesh.IsNull()) continue;
        chord_error_ = std::max(chord_error_, mesh->Deflection());
        bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int t = 1; t <= mesh->NbTriangles(); ++t) {
          int a, b, c;
          mesh->Triangle(t).Get(a, b, c);
          if (reversed) std::swap(b, c);
          triangles.push_back({mesh->Node(a).Transformed(face_location.Transformation()),
                               mesh->Node(b).Transformed(face_location.Transformation()),
                               mesh->Node(c).Transformed(face_location.Transformation())});
        }
      }
      if (!triangles.empty()) solids.push_back(std::move(triangles));
    }
    return meshed_.emplace(product_key(product), std::move(solids)).first->second;
  }

  static std::string product_key(const TDF_Label& label) {
    TCollection_AsciiString entry;
    TDF_Tool::Entry(label, entry);
    return entry.ToCString();
  }

  struct FaceDirection {
    gp_Dir direction;
    bool plane;  // a plane normal (else a cylinder or cone axis)
  };

  // Plane normals and cylinder / cone axes of a product, in its own frame.
  const std::vector<FaceDirection>& product_directions(const TDF_Label& product) {
    auto found = directions_.find(product_key(product));
    if (found != directions_.end()) return found->second;
    std::vector<FaceDirection> out;
    TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(product);
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
      BRepAdaptor_Surface surface(TopoDS::Face(f.Current()));
      switch (surface.GetType()) {
        case GeomAbs_Plane: out.push_back({surface.Plane().Axis().Direction(), true}); break;
        case GeomAbs_Cylinder: out.push_back({surface.Cylinder().Axis().Direction(), false}); break;
        case GeomAbs_Cone: out.push_back({surface.Cone().Axis().Direction(), false}); break;
        default: break;
      }
    }
    return directions_.emplace(product_key(product), std::move(out)).first->second;
  }

  // The cylinder a face lies on, in the product's frame, where the B-rep states one. Exporters
  // that write cylinders as B-splines (OpenCASCADE 7.1 wrote every cylinder of as1 so, cubic in
  // one direction) give none: OpenCASCADE 7.6's ShapeCustom_Surface::ConvertToAnalytical did not
  // recognise them even at 0.1 mm, so such files get no fits.
  static std::optional<gp_Cylinder> face_cylinder(const TopoDS_Face& face) {
    BRepAdaptor_Surface surface(face);
    if (surface.GetType() == GeomAbs_Cylinder) return surface.Cylinder();
    if (surface.GetType() == GeomAbs_BSplineSurface || surface.GetType() == GeomAbs_BezierSurface) return spline_cylinder(surface);
    return std::nullopt;
  }

  // A free-form face that is a cylinder all the same (some exporters write every cylinder as a
  // B-spline: as1's do, to 1e-11 mm): sampled on a 7 x 7 grid of its parameters, every normal
  // perpendicular to one axis and every point at one distance from one axis line, to 1e-6 mm
  // (the tolerance that groups faces of one cylinder below). Evidence for fits only, like the
  // analytic cylinders; OpenCASCADE 7.6's own conversion did not recognise these.
  static std::optional<gp_Cylinder> spline_cylinder(const BRepAdaptor_Surface& surface) {
    constexpr int n = 7;
    constexpr double tolerance = 1e-6;
    std::vector<gp_Pnt> points;
    std::vector<gp_Vec> normals;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u = surface.FirstUParameter() + (surface.LastUParameter() - surface.FirstUParameter()) * i / (n - 1);
        const double v = surface.FirstVParameter() + (surface.LastVParameter() - surface.FirstVParameter()) * j / (n - 1);
        gp_Pnt p;
        gp_Vec du, dv;
        surface.D1(u, v, p, du, dv);
        const gp_Vec normal = du.Crossed(dv);
        if (normal.Magnitude() < 1e-12) continue;  // a degenerate corner of the patch
        points.push_back(p);
        normals.push_back(normal.Normalized());
      }
    if (points.size() < 8) return std::nullopt;
    gp_Vec widest;  // the axis: across the two normals furthest apart
    for (const gp_Vec& m : normals)
      if (normals[0].Crossed(m).Magnitude() > widest.Magnitude()) widest = normals[0].Crossed(m);
    if (widest.Magnitude() < 1e-3) return std::nullopt;  // (nearly) flat
    const gp_Vec a = widest.Normalized();
    for (const gp_Vec& m : normals)
      if (std::abs(m.Dot(a)) > 1e-9) return std::nullopt;
    const gp_Vec x = (std::abs(a.X()) < 0.9 ? gp_Vec(1, 0, 0) : gp_Vec(0, 1, 0)).Crossed(a).Normalized(), y = a.Crossed(x);
    // Least squares in the plane across the axis: point = centre + r * normal.
    double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, rhs[3] = {0, 0, 0};
    std::vector<std::array<double, 4>> planar;  // qx, qy, mx, my
    for (size_t k = 0; k < points.size(); ++k) {
      const gp_Vec p(points[k].XYZ());
      double mx = normals[k].Dot(x), my = normals[k].Dot(y);
      const double length = std::hypot(mx, my);
      mx /= length, my /= length;
      planar.push_back({p.Dot(x), p.Dot(y), mx, my});
      const double r1[3] = {1, 0, mx}, r2[3] = {0, 1, my};
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m[r][c] += r1[r] * r1[c] + r2[r] * r2[c];
        rhs[r] += r1[r] * planar.back()[0] + r2[r] * planar.back()[1];
      }
    }
    auto det = [](const double (&d)[3][3]) {
      return d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
             d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    };
    const double whole = det(m);
    if (std::abs(whole) < 1e-12) return std::nullopt;
    double solution[3];
    for (int k = 0; k < 3; ++k) {
      double d[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) d[r][c] = c == k ? rhs[r] : m[r][c];
      solution[k] = det(d) / whole;
    }
    const double radius = std::abs(solution[2]);
    if (radius < tolerance) return std::nullopt;
    for (const auto& q : planar)
      if (std::abs(std::hypot(q[0] - solution[0], q[1] - solution[1]) - radius) > tolerance) return std::nullopt;
    const gp_Pnt centre((x * solution[0] + y * solution[1]).XYZ());
    return gp_Cylinder(gp_Ax3(centre, gp_Dir(a), gp_Dir(x)), radius);
  }

  // The cylinders of a product in its own frame: its cylindrical faces grouped by axis line,
  // radius and side (a hole is often two half faces split at a seam). The side, axial extent and
  // angle covered come from the face's triangulation (its boundary nodes lie on the face's edges),
  // which serves analytic and recognised B-spline faces alike. Groups covering less than half a
  // turn (fillets, rounded edges) say nothing about fits and are dropped.
  const std::vector<CadCylinder>& product_cylinders(const TDF_Label& product) {
    auto found = cylinders_.find(product_key(product));
    if (found != cylinders_.end()) return found->second;
    std::vector<CadCylinder> groups;
    // Faces of one cylinder share their axis and radius to the digits CAD writes; 1e-6 mm
    // tells apart what a designer would (a fit's tolerance is microns, 1e-3 mm).
    constexpr double same = 1e-6;
    TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(product);
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
      const TopoDS_Face& face = TopoDS::Face(f.Current());
      const std::optional<gp_Cylinder> cylinder = face_cylinder(face);
      if (!cylinder) continue;
      TopLoc_Location face_location;
      Handle(Poly_Triangulation) mesh = BRep_Tool::Triangulation(face, face_location);
      if (mesh.IsNull() || mesh->NbTriangles() == 0) continue;
      const gp_Trsf to_product = face_location.Transformation();
      const gp_Pnt location = cylinder->Location();
      const gp_Dir d = cylinder->Axis().Direction();
      const gp_Dir x = cylinder->XAxis().Direction(), y = d.Crossed(x);
      std::vector<double> angles;
      double lo = INFINITY, hi = -INFINITY;
      for (int i = 1; i <= mesh->NbNodes(); ++i) {
        const gp_Vec v(location, mesh->Node(i).Transformed(to_product));
        lo = std::min(lo, v.Dot(gp_Vec(d))), hi = std::max(hi, v.Dot(gp_Vec(d)));
        angles.push_back(std::atan2(v.Dot(gp_Vec(y)), v.Dot(gp_Vec(x))));
      }
      std::sort(angles.begin(), angles.end());
      double gap = angles.front() + 2 * M_PI - angles.back();
      for (size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
      // The side: triangle normals (outward for the solid, with the face's orientation) against
      // the radial direction at their centroids.
      double outward = 0;
      const bool reversed = face.Orientation() == TopAbs_REVERSED;
      for (int t = 1; t <= mesh->NbTriangles(); ++t) {
        int a, b, c;
        mesh->Triangle(t).Get(a, b, c);
        if (reversed) std::swap(b, c);
        const gp_Pnt pa = mesh->Node(a).Transformed(to_product), pb = mesh->Node(b).Transformed(to_product),
                     pc = mesh->Node(c).Transformed(to_product);
        const gp_Vec normal = gp_Vec(pa, pb).Crossed(gp_Vec(pa, pc));
        const gp_Vec centre((pa.XYZ() + pb.XYZ() + pc.XYZ()) / 3 - location.XYZ());
        outward += normal.Dot(centre - gp_Vec(d) * centre.Dot(gp_Vec(d)));
      }
      CadCylinder c;
      c.outer = outward > 0;
      c.radius = cylinder->Radius();
      c.span = 2 * M_PI - gap;
      // Axis direction made canonical (first non-zero component positive) and the origin the
      // axis point nearest the product's origin, so that faces of one cylinder compare equal.
      double sense = 1;
      for (double k : {d.X(), d.Y(), d.Z()})
        if (std::abs(k) > 1e-12) {
          sense = k > 0 ? 1 : -1;
          break;
        }
      const double shift = gp_Vec(location.XYZ()).Dot(gp_Vec(d));
      const gp_XYZ origin = location.XYZ() - d.XYZ() * shift;
      c.axis = {sense * d.X(), sense * d.Y(), sense * d.Z()};
      c.origin = {origin.X(), origin.Y(), origin.Z()};
      c.from = sense > 0 ? lo + shift : -(hi + shift);
      c.to = sense > 0 ? hi + shift : -(lo + shift);
      auto close = [&](const std::array<double, 3>& a, const std::array<double, 3>& b, double tolerance) {
        return std::abs(a[0] - b[0]) <= tolerance && std::abs(a[1] - b[1]) <= tolerance && std::abs(a[2] - b[2]) <= tolerance;
      };
      auto group = std::find_if(groups.begin(), groups.end(), [&](const CadCylinder& g) {
        return g.outer == c.outer && std::abs(g.radius - c.radius) <= same && close(g.axis, c.axis, 1e-9) && close(g.origin, c.origin, same);
      });
      if (group == groups.end()) {
        groups.push_back(c);
      } else {
        group->from = std::min(group->from, c.from);
        group->to = std::max(group->to, c.to);
        group->span = std::min(group->span + c.span, 2 * M_PI);
      }
    }
    std::erase_if(groups, [](const CadCylinder& g) { return g.span < M_PI * (1 - 1e-6); });
    return cylinders_.emplace(product_key(product), std::move(groups)).first->second;
  }

  // A product's cylinders placed by an instance's (rigid, possibly scaled) transformation.
  static std::vector<CadCylinder> placed_cylinders(const std::vector<CadCylinder>& cylinders, const gp_Trsf& transform) {
    std::vector<CadCylinder> out;
    const double scale = std::abs(transform.ScaleFactor());
    for (CadCylinder c : cylinders) {
      gp_Pnt origin(c.origin[0], c.origin[1], c.origin[2]);
      gp_Dir axis(c.axis[0], c.axis[1], c.axis[2]);
      origin.Transform(transform);
      axis.Transform(transform);
      c.origin = {origin.X(), origin.Y(), origin.Z()};
      c.axis = {axis.X(), axis.Y(), axis.Z()};
      c.radius *= scale, c.from *= scale, c.to *= scale;
      out.push_back(c);
    }
    return out;
  }

  // Axes count at once; a plane normal counts when planar faces of two instances share it (the
  // analogue of a coincident mate), decided in finish_directions().
  void add_directions(const TDF_Label& product, const gp_Trsf& transform) {
    std::set<std::string> planes_here;
    for (FaceDirection face : product_directions(product)) {
      gp_Dir d = face.direction;
      d.Transform(transform);
      const Vec3 v = direction_from_cad(d.X(), d.Y(), d.Z());
      for (const Vec3& p : {v, Rational(-1) * v}) {
        std::string key = to_string(p);
        if (!face.plane) {
          if (seen_directions_.insert(key).second) assembly_.candidate_directions.push_back(p);
        } else if (planes_here.insert(key).second && ++plane_instances_[key] == 2) {
          plane_normals_.push_back(p);
        }
      }
    }
  }

  void finish_directions() {
    for (const Vec3& p : plane_normals_)
      if (seen_directions_.insert(to_string(p)).second) assembly_.candidate_directions.push_back(p);
  }

  void add_instance(const TDF_Label& product, const TopLoc_Location& location, const std::string& named, Part* unit) {
    const auto& solids = product_solids(product);
    if (solids.empty()) return;
    std::string product_name = label_name(product);
    if (generic_name(product_name) && !named.empty()) product_name = named;
    if (product_name.empty()) product_name = "Part";
    Part own;
    Part& part = unit ? *unit : own;  // a kept-together subassembly's leaves are solids of one part
    if (!unit) part.name = product_name + "-" + std::to_string(++occurrences_[product_name]);
    const gp_Trsf transform = location.Transformation();
    add_directions(product, transform);
    for (const CadCylinder& c : placed_cylinders(product_cylinders(product), transform)) part.cylinders.push_back(c);
    for (const auto& triangles : solids) {
      TriangleMesh mesh;
      for (const auto& t : triangles) {
        std::array<uint32_t, 3> face;
        for (int k = 0; k < 3; ++k) {
          gp_Pnt p = t[k].Transformed(transform);
          face[k] = static_cast<uint32_t>(mesh.vertices.size());
          mesh.vertices.push_back({rational_on_decimal_grid(p.X(), kGridPlaces), rational_on_decimal_grid(p.Y(), kGridPlaces),
                                   rational_on_decimal_grid(p.Z(), kGridPlaces)});
        }
        mesh.triangles.push_back(face);
      }
      weld_equal_vertices(mesh);
      part.solids.push_back(std::move(mesh));
    }
    if (!unit) assembly_.parts.push_back(std::move(part));
  }

  std::string path_;
  StepImportOptions options_;
  Handle(XCAFDoc_ShapeTool) shapes_;
  std::map<std::string, std::vector<std::vector<std::array<gp_Pnt, 3>>>> meshed_;
  bool meshed_in_a_child_ = false;  // the triangulations are on the faces already
  std::map<std::string, TopoDS_Shape> healed_;  // by product_key: healed B-reps, meshed
  double chord_error_ = 0;  // the largest of the faces' triangulations (OpenCASCADE measures it)
  std::map<std::string, int> occurrences_;
  std::map<std::string, int> sub_occurrences_;  // subassembly instances per product
  std::set<std::string> kept_;                  // keep_together names that matched
  std::map<std::string, std::vector<FaceDirection>> directions_;
  std::map<std::string, std::vector<CadCylinder>> cylinders_;
  std::set<std::string> seen_directions_;
  std::map<std::string, int> plane_instances_;
  std::vector<Vec3> plane_normals_;
  Assembly assembly_;
};

}  // namespace

Assembly import_step(const std::string& path, const StepImportOptions& options, StepImportReport* report) {
  if (!std::filesystem::exists(path)) throw_input_error(path, 0, "STEP file not found");
  StepImportReport local;
  return Importer(path, options).run(report ? *report : local);
}

std::string opencascade_version() { return OCC_VERSION_COMPLETE; }

}  // namespace apart
