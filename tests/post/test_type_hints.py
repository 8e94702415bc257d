"""The toolkit's convention: every public top-level function (name not starting with "_") of
the modules in HINTED_MODULES has a type hint on each argument, a return annotation and a
docstring. The modules are read with ast, not imported (cracks_view.py runs on import)."""

import ast
import os
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POST = os.path.join(REPO, "post")

# Modules that follow the convention; add a module here once its public functions do.
HINTED_MODULES = (
    "softbond.analysis",
    "softbond.analyze",
    "softbond.plots",
    "softbond.interrupts",
    "softbond.envelope",
    "softbond.toughness",
    "softbond.labrun",
    "softbond.calibrate_targets",
    "softbond.paraview.crack_common",
    "softbond.paraview.crack_state",
    "softbond.paraview.render_cracks",
    "softbond.paraview.cracks_view",
)


def module_path(module):
    """The source file of a dotted module name under post/."""
    return os.path.join(POST, *module.split(".")) + ".py"


def public_functions(source):
    """The public top-level function definitions of a module's source."""
    tree = ast.parse(source)
    return [node for node in tree.body
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
            and not node.name.startswith("_")]


def missing_hints(function):
    """The arguments without a type hint, and "return" when the return is not annotated."""
    args = function.args
    named = args.posonlyargs + args.args + args.kwonlyargs
    missing = [a.arg for a in named if a.annotation is None]
    for star, arg in (("*", args.vararg), ("**", args.kwarg)):
        if arg is not None and arg.annotation is None:
            missing.append(star + arg.arg)
    if function.returns is None:
        missing.append("return")
    return missing


def read(module):
    with open(module_path(module)) as handle:
        return handle.read()


class TypeHints(unittest.TestCase):
    def test_every_public_function_has_hinted_arguments_and_return(self):
        for module in HINTED_MODULES:
            for function in public_functions(read(module)):
                with self.subTest(module=module, function=function.name):
                    self.assertEqual(missing_hints(function), [],
                                     "%s.%s (line %d) lacks type hints"
                                     % (module, function.name, function.lineno))

    def test_every_public_function_has_a_docstring(self):
        for module in HINTED_MODULES:
            for function in public_functions(read(module)):
                with self.subTest(module=module, function=function.name):
                    self.assertIsNotNone(ast.get_docstring(function),
                                         "%s.%s (line %d) has no docstring"
                                         % (module, function.name, function.lineno))

    def test_every_listed_module_has_public_functions(self):
        for module in HINTED_MODULES:
            with self.subTest(module=module):
                self.assertTrue(public_functions(read(module)))

    def test_the_check_names_each_argument_and_the_return_without_a_hint(self):
        source = ("def plain(a, b: int = 1, *rest, key, **options):\n    pass\n"
                  "def hinted(a: int, *rest: str, **options: float) -> None:\n    pass\n"
                  "def _private(a):\n    pass\n")
        functions = public_functions(source)
        self.assertEqual([f.name for f in functions], ["plain", "hinted"])
        self.assertEqual(missing_hints(functions[0]), ["a", "key", "*rest", "**options", "return"])
        self.assertEqual(missing_hints(functions[1]), [])


if __name__ == "__main__":
    unittest.main()
