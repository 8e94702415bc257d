"""The crack schema of contact_models/softbond_crack_schema.h as post/ and the docs read it."""

import os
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


if __name__ == "__main__":
    unittest.main()
