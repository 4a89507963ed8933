"""onlab's laboratory scripts as a package: the docs' pages and figures made from the studies'
JSON (docs/data/). One job a module, each runnable with a main(), nothing run at import:

- load: reads docs/data/ into one Data (python3 -m lab.load DOCS: what is there)
- stats: presents the statistics that the studies' JSON carries (the sign tests the C++ ran)
- figures: docs/tradeoff.png and docs/scaling.png (matplotlib)
- sections: the Markdown text, one function a section (python3 -m lab.sections DOCS NAME)
- pages: docs/tradeoff.md and docs/lut-study.md, and the figures (scripts/tradeoff runs it)
- floor: the unlit floor's steps as shader trees (scripts/instructions.py, scripts/floor_time.py)
- old_forms: the forms the shaders replaced, measured in a worktree of a commit that had them

Run from scripts/ (python3 -m lab.NAME) or with scripts/ on PYTHONPATH."""
