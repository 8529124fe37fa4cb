#include "written_step.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_Copy.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <gp_Ax2.hxx>

#include <stdexcept>

namespace apart::test {

namespace {
TopoDS_Shape cylinder(double x, double y, double z_from, double z_to, double radius) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z_from), gp_Dir(0, 0, 1)), radius, z_to - z_from).Shape();
}
TopoDS_Shape cut(const TopoDS_Shape& from, const TopoDS_Shape& away) {
  BRepAlgoAPI_Cut op(from, away);
  if (!op.IsDone()) throw std::runtime_error("OpenCASCADE's cut failed");
  return op.Shape();
}
}  // namespace

TopoDS_Shape written_brep(const StepSolid& s) {
  TopoDS_Shape shape;
  if (s.tube) {
    shape = cut(cylinder(s.centre[0], s.centre[1], s.z_from, s.z_to, s.outer), cylinder(s.centre[0], s.centre[1], s.z_from - 1, s.z_to + 1, s.inner));
  } else if (s.cylinder) {
    shape = cylinder(s.centre[0], s.centre[1], s.z_from, s.z_to, s.outer);
  } else {
    shape = BRepPrimAPI_MakeBox(gp_Pnt(s.lo[0], s.lo[1], s.lo[2]), gp_Pnt(s.hi[0], s.hi[1], s.hi[2])).Shape();
    for (const StepSolid::Cylinder& h : s.holes) shape = cut(shape, cylinder(h.x, h.y, h.z_from, h.z_to, h.radius));
  }
  if (s.brep == "solid") return shape;
  BRep_Builder builder;
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) faces.push_back(TopoDS::Face(f.Current()));
  if (s.brep == "shell") {
    TopExp_Explorer shell(shape, TopAbs_SHELL);
    return shell.Current();
  }
  if (s.brep == "loose faces" || s.brep == "open") {
    TopoDS_Compound loose;
    builder.MakeCompound(loose);
    for (size_t i = 0; i + (s.brep == "open" ? 1 : 0) < faces.size(); ++i) builder.Add(loose, BRepBuilderAPI_Copy(faces[i]).Shape());
    return loose;
  }
  if (s.brep == "reversed face") {
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    for (size_t i = 0; i < faces.size(); ++i) builder.Add(shell, i == 0 ? faces[i].Reversed() : faces[i]);
    TopoDS_Solid solid;
    builder.MakeSolid(solid);
    builder.Add(solid, shell);
    return solid;
  }
  throw std::runtime_error("written_brep: no B-rep kind '" + s.brep + "'");
}

void write_step(const std::string& path, const std::vector<StepSolid>& solids) {
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const TDF_Label root = shapes->NewShape();
  TDataStd_Name::Set(root, "written");
  for (const StepSolid& s : solids) {
    const TopoDS_Shape shape = written_brep(s);
    const TDF_Label part = shapes->AddShape(shape, false);
    TDataStd_Name::Set(part, TCollection_ExtendedString(s.name.c_str(), true));
    const TDF_Label instance = shapes->AddComponent(root, part, TopLoc_Location());
    TDataStd_Name::Set(instance, TCollection_ExtendedString((s.name + "-1").c_str(), true));
  }
  shapes->UpdateAssemblies();
  // The writer's statistics go to the default messenger's printers: none while it writes.
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  const Message_SequenceOfPrinters printers = messenger->Printers();
  messenger->ChangePrinters().Clear();
  STEPCAFControl_Writer writer;
  writer.SetNameMode(true);
  const bool written = writer.Transfer(doc, STEPControl_AsIs) && writer.Write(path.c_str()) == IFSelect_RetDone;
  for (Message_SequenceOfPrinters::Iterator it(printers); it.More(); it.Next()) messenger->AddPrinter(it.Value());
  if (!written) throw std::runtime_error("OpenCASCADE could not write " + path);
}

}  // namespace apart::test
