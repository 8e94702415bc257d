"""post/softbond/plots.py: the shared plotting helpers of the study drivers."""

import os
import tempfile
import unittest

import numpy as np

from softbond import plots as spl


def bar_heights(axes):
    return [patch.get_height() for patch in axes.patches]


class RoseTest(unittest.TestCase):
    def polar(self):
        figure, axes = spl.plt.subplots(subplot_kw={"projection": "polar"})
        self.addCleanup(spl.plt.close, figure)
        return axes

    def test_bars_are_the_counts_per_bin_of_each_group(self):
        axes = self.polar()
        spl.rose(axes, [([5, 15, 15, 89.9], "b", "t"), ([45], "g", "s")])
        heights = bar_heights(axes)
        # 9 bins of 10 deg per group; 89.9 falls in the closed last bin.
        self.assertEqual(heights[:9], [1, 2, 0, 0, 0, 0, 0, 0, 1])
        self.assertEqual(heights[9:], [0, 0, 0, 0, 1, 0, 0, 0, 0])

    def test_normalised_bars_of_a_group_sum_to_one(self):
        axes = self.polar()
        spl.rose(axes, [([5, 15, 15, 80], "b", "t")], normalise=True)
        # Four values: fractions are multiples of 1/4, exact in binary.
        self.assertEqual(sum(bar_heights(axes)), 1.0)

    def test_mirror_repeats_every_bar_half_a_turn_later(self):
        axes = self.polar()
        spl.rose(axes, [([10, 100], "b", "t")], span_deg=180, bin_deg=15,
                 mirror=True)
        patches = axes.patches
        self.assertEqual(len(patches), 24)
        first, mirrored = patches[0].get_x(), patches[12].get_x()
        self.assertAlmostEqual(mirrored - first, np.pi, places=12)


class OverlayAndSaveTest(unittest.TestCase):
    def test_overlay_draws_ours_and_the_papers(self):
        figure, axes = spl.overlay([1, 2], [3, 4], [0.1, 0.2], [1, 2], [5, 6],
                                   xlabel="chi", ylabel="UCS (MPa)")
        labels = [t.get_text() for t in axes.get_legend().get_texts()]
        self.assertEqual(labels, ["Ma & Huang", "this model"])
        paper = [l for l in axes.get_lines() if l.get_label() == "Ma & Huang"]
        self.assertEqual(list(paper[0].get_ydata()), [5, 6])
        spl.plt.close(figure)

    def test_save_replaces_the_suffix_and_refuses_other_formats(self):
        with tempfile.TemporaryDirectory() as tmp:
            figure, _ = spl.overlay([1], [1], None, None, None)
            path = spl.save(figure, os.path.join(tmp, "fig.png"), fmt="svg")
            self.assertEqual(path, os.path.join(tmp, "fig.svg"))
            self.assertTrue(os.path.isfile(path))
            with self.assertRaisesRegex(ValueError, "accepted png, pdf, svg"):
                spl.save(figure, os.path.join(tmp, "fig"), fmt="jpg")


if __name__ == "__main__":
    unittest.main()
