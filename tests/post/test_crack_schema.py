"""The crack schema of contact_models/softbond_crack_schema.h as post/ and the docs read it."""

import ast
import os
import re
import unittest

from softbond import analysis as sp

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class CrackSchema(unittest.TestCase):
    def test_every_column_has_a_name_an_si_unit_and_a_meaning(self):
        columns = sp.crack_schema()
        self.assertEqual(len(columns), 26)
        self.assertEqual(len({c["name"] for c in columns}), len(columns), "names are unique")
        for c in columns:
            self.assertTrue(c["unit"] and c["meaning"], c["name"])
        self.assertEqual([c["name"] for c in columns[:5]], ["step", "time_s", "id1", "id2", "mode"])

    def test_modes_are_the_named_constants_of_the_records_header(self):
        self.assertEqual((sp.MODE_TENSILE, sp.MODE_SHEAR), (1, 2))

    def test_the_docs_column_table_is_the_one_generated_from_the_schema(self):
        with open(os.path.join(REPO, "doc", "fix_softbond_cracks.md")) as handle:
            doc = handle.read()
        self.assertIn(sp.crack_schema_markdown(), doc)

    def test_vtk_arrays_are_the_ones_fix_softbond_cracks_has_always_written(self):
        arrays = {c["vtk"] for c in sp.crack_schema() if c["vtk"]}
        self.assertEqual(arrays, {"step", "mode", "normal", "radius", "released_J"})

    def test_the_paraview_readme_names_every_vtk_array(self):
        with open(os.path.join(REPO, "post", "softbond", "paraview", "README.md")) as handle:
            readme = handle.read()
        for array in sorted({c["vtk"] for c in sp.crack_schema() if c["vtk"]}):
            self.assertIn("`%s`" % array, readme, array)


# The functions outside analysis.py that read cracks.csv rows by column name.
CRACK_READERS = (("post/softbond/attribution.py", "stretch_bending_fractions"),
                 ("post/softbond/reproduce_report.py", "crack_dips"),
                 ("post/softbond/paraview/crack_state.py", "csv_cracks"),
                 ("post/softbond/paraview/render_cracks.py", "polydata_from_csv"))


def columns_read(path, function):
    """Column names a function reads: keys of cracks[...] and r[...], and the names of a
    `for name in (...)` loop over columns."""
    with open(os.path.join(REPO, path)) as handle:
        tree = ast.parse(handle.read())
    func = next(n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef) and n.name == function)
    names = set()
    for node in ast.walk(func):
        if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Name)
                and node.value.id in ("cracks", "r") and isinstance(node.slice, ast.Constant)):
            names.add(node.slice.value)
        if isinstance(node, ast.For) and isinstance(node.iter, ast.Tuple):
            names.update(e.value for e in node.iter.elts if isinstance(e, ast.Constant))
    return names


def backticked_names(text):
    """The column-like names (word characters only) in backticks, comma lists split."""
    names = set()
    for quoted in re.findall(r"`([^`]+)`", text):
        names.update(w for w in quoted.split(",") if re.fullmatch(r"\w+", w))
    return names


class EveryListOfCrackColumnsIsTheSchemas(unittest.TestCase):
    def setUp(self):
        self.schema = {c["name"] for c in sp.crack_schema()}

    def test_the_crack_readers_read_only_schema_columns(self):
        for path, function in CRACK_READERS:
            names = columns_read(path, function)
            self.assertTrue(names, (path, function))
            self.assertLessEqual(names, self.schema, (path, function))

    def test_the_analysis_column_constants_are_schema_columns(self):
        for name in (sp.BENDING_SHARE, sp.PHASE):
            self.assertIn(name, self.schema)

    def test_post_readme_names_schema_columns(self):
        with open(os.path.join(REPO, "post", "README.md")) as handle:
            text = handle.read()
        part = text[text.index("- `cracks.csv`:"):text.index("- `stop.json`")]
        names = backticked_names(part)
        self.assertGreaterEqual(len(names), 10)
        self.assertLessEqual(names, self.schema)

    def test_paraview_readme_names_schema_columns(self):
        with open(os.path.join(REPO, "post", "softbond", "paraview", "README.md")) as handle:
            text = handle.read()
        start = text.index("(positions")
        names = backticked_names(text[start:text.index(")", start)])
        self.assertEqual(len(names), 8)
        self.assertLessEqual(names, self.schema)


if __name__ == "__main__":
    unittest.main()
