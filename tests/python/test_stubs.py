"""The type stubs (python/apart.pyi) against the module they describe: the same public names, the
same members per class, and per function and method the same parameter names in the same order
as pybind11's own signature line, so the stubs cannot drift from the module unnoticed."""
import ast
import pathlib
import re

import apart

STUBS = pathlib.Path(__file__).resolve().parents[2] / "python" / "apart.pyi"


def stub_tree():
    tree = ast.parse(STUBS.read_text(encoding="utf-8"))
    functions, classes = {}, {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            functions[node.name] = node
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = {n.name: n for n in node.body if isinstance(n, ast.FunctionDef)}
    return functions, classes


def stub_parameters(node):
    names = [a.arg for a in node.args.args if a.arg != "self"]
    if node.args.kwarg:
        names.append("**")
    return names


def module_parameters(routine):
    """Parameter names from pybind11's signature line, e.g. 'load(path: str, **kwargs) -> ...'."""
    line = routine.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    names = []
    depth, current = 0, ""
    for c in inside + ",":
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        if c == "," and depth == 0:
            name = current.strip().split(":")[0].split("=")[0].strip()
            if name.startswith("**"):
                names.append("**")
            elif name and name != "self":
                names.append(name)
            current = ""
        else:
            current += c
    return names


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stubs_name_every_public_name_and_no_other():
    functions, classes = stub_tree()
    assert set(functions) | set(classes) == public(apart)


def test_functions_take_the_parameters_the_stubs_give():
    functions, _ = stub_tree()
    for name, node in functions.items():
        assert stub_parameters(node) == module_parameters(getattr(apart, name)), name


def test_classes_have_the_members_the_stubs_give():
    _, classes = stub_tree()
    for name, members in classes.items():
        cls = getattr(apart, name)
        if name == "InputError":
            assert issubclass(cls, ValueError)
            continue
        assert set(members) == public(cls), name
        for member, node in members.items():
            attribute = getattr(cls, member)
            if isinstance(attribute, property):
                assert any(isinstance(d, ast.Name) and d.id == "property" for d in node.decorator_list), f"{name}.{member}"
            else:
                assert stub_parameters(node) == module_parameters(attribute), f"{name}.{member}"
