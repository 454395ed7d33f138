"""The benchmarks: ``make bench`` (``run.py`` and the sections it runs, one module each) and ``make load`` (``load.py``).

``run.py`` is run as a script (``python benchmarks/run.py``); it puts the repository on ``sys.path`` first, so its
modules import each other as ``benchmarks.*`` and the tests' drivetrains as ``tests.cases`` (the child processes
the sections start inherit that path).
"""
