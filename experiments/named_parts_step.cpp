#include "named_parts_step.h"

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>

bool write_named_parts(const char* path, const std::string& root_name, const std::vector<std::pair<std::string, TopoDS_Shape>>& parts) {
  Handle(TDocStd_Document) doc;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", doc);
  Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
  const TDF_Label root = shapes->NewShape();
  TDataStd_Name::Set(root, TCollection_ExtendedString(root_name.c_str(), true));
  for (const auto& [name, shape] : parts) {
    const TDF_Label part = shapes->AddShape(shape, false);
    TDataStd_Name::Set(part, TCollection_ExtendedString(name.c_str(), true));
    const TDF_Label instance = shapes->AddComponent(root, part, TopLoc_Location());
    TDataStd_Name::Set(instance, TCollection_ExtendedString((name + "-1").c_str(), true));
  }
  shapes->UpdateAssemblies();
  Message::DefaultMessenger()->ChangePrinters().Clear();
  STEPCAFControl_Writer writer;
  writer.SetNameMode(true);
  return writer.Transfer(doc, STEPControl_AsIs) && writer.Write(path) == IFSelect_RetDone;
}
