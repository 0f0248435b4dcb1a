"""Every public function has a docstring, and the .pyi stubs name every public name of the
module (so that editors complete them all)."""
import ast
import inspect
import os

import eldyn
import eldyn.dask

STUBS = os.path.dirname(eldyn.__file__)
MODULES = {"__init__": eldyn, "recursive": eldyn.recursive, "lagrange": eldyn.lagrange,
           "batch": eldyn.batch, "control": eldyn.control, "dask": eldyn.dask,
           "identities": eldyn.identities}
if eldyn.has_symbolic:
    MODULES["symbolic"] = eldyn.symbolic


def public(module):
    return {k for k, v in vars(module).items()
            if not k.startswith("_") and not inspect.ismodule(v)
            and getattr(v, "__module__", module.__name__) not in ("typing", "numpy")}


def stub_names(name):
    tree = ast.parse(open(os.path.join(STUBS, name + ".pyi")).read())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        elif isinstance(node, ast.ImportFrom):
            names.update(a.asname or a.name for a in node.names)
    return names


def test_stubs_cover_the_module():
    for name, module in MODULES.items():
        missing = {k for k in public(module) - stub_names(name)
                   if not inspect.ismodule(getattr(module, k))}
        missing -= {"FUNCTIONS"} if name == "dask" else set()
        assert not missing, "%s.pyi lacks %s" % (name, sorted(missing))


def test_every_function_has_a_docstring():
    for name, module in MODULES.items():
        for k in public(module):
            v = getattr(module, k)
            if callable(v):
                assert (v.__doc__ or "").strip(), "%s.%s has no docstring" % (name, k)
