// Load an assembly and check it exactly: parts, contacts, defects.
//   inspect_assembly FILE        (assembly YAML, STEP or mesh assembly)
#include <apart/core/error.h>
#include <apart/geometry/check_assembly.h>
#include <apart/pipeline/pipeline.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: inspect_assembly FILE\n";
    return 2;
  }
  try {
    apart::InputOptions input;
    input.path = argv[1];
    apart::Assembly assembly = apart::load_input(input);
    apart::AssemblyCheck check = apart::check_assembly(assembly);
    std::cout << assembly.parts.size() << " parts, " << check.contacts.size() << " contacts, " << check.findings.size()
              << " defects\n";
    for (const apart::Contact& c : check.contacts)
      std::cout << "  " << assembly.parts[c.first].name << " -- " << assembly.parts[c.second].name << ": "
                << apart::to_string(c.kind) << "\n";
    for (const apart::Finding& f : check.findings) std::cout << "  " << f.describe() << "\n";
    return check.valid() ? 0 : 1;
  } catch (const apart::InputError& e) {  // bad input: the message names the file and the problem
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
