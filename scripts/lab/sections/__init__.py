"""The Markdown text of the docs' pages, a module a part of them (bench, shading, instructions,
old_forms, scaling, lut); each section a function of the data (lab.load's Data). Usage:
python3 -m lab.sections DOCS NAME prints one section (NAME from SECTIONS)."""
import sys


def sections():
    """{name: function of a Data -> Markdown}: every section a page is made of."""
    from lab.sections import bench, instructions, lut, old_forms, scaling, shading
    return {
        "geometry": lambda d: bench.geometry_section(d.bench_mesh, d.bench, d.scaling),
        "shading": shading.shading_analysis,
        "instructions": instructions.instruction_analysis,
        "old-forms": lambda d: old_forms.replaced_forms(d.old_forms),
        "bench-table": lambda d: bench.bench_table(d.bench, d.truth),
        "targets": lambda d: bench.targets(d.bench),
        "uniform": lambda d: bench.uniform_table(d.bench_uniform),
        "robustness": lambda d: bench.robustness(d.bench),
        "counts-and-time": lambda d: bench.counts_and_time(d.bench),
        "scaling": lambda d: scaling.scaling_commentary(d.scaling),
        "same-frame": lambda d: scaling.same_frame(d.bench, d.scaling),
        "lut-study": lambda d: lut.lut_study_page(d.lut, d.lut_md, d.bench),
    }


def main(argv=None):
    from lab.load import load
    argv = sys.argv[1:] if argv is None else argv
    known = sections()
    if len(argv) != 2 or argv[1] not in known:
        print("usage: python3 -m lab.sections DOCS NAME (NAME: %s)" % ", ".join(known),
              file=sys.stderr)
        return 2
    print(known[argv[1]](load(argv[0])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
