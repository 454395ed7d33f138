"""A matrix with row and column labels, held sparse, shown symbolically, exactly or as floats.

Entries are stored sparse because drivetrain matrices are: a chain of 10,000 shafts has a
10,000 x 10,000 A with a few nonzeros per row. Dense forms (sympy ``Matrix``, numpy array,
text and LaTeX) are built on first use and cached.

Symbolic entries are small sympy expressions (Step I, J_x, C) or, for the products of Step II,
:class:`~gearspace.core.domains.RationalFunction` values kept in FLINT: their text is printed
from the polynomials (:mod:`gearspace.core.printing`) and their sympy form built only on demand.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cached_property
from operator import itemgetter
from typing import Any, Literal

import numpy as np
import scipy.sparse
import sympy
from sympy.polys.domains import QQ

from .domains import RationalFunction
from .printing import SYMBOLIC_FORMS, Definition, Style, SymbolicForm, Text, entry_text


def to_sympy(entry: Any) -> sympy.Expr:
    """A symbolic entry as a sympy expression (a FLINT-held :class:`RationalFunction` converted, others as they are)."""
    return entry.to_sympy() if isinstance(entry, RationalFunction) else entry


# Beyond this many rows or columns a notebook shows the repr, not the LaTeX (MathJax would stall).
LATEX_DISPLAY_LIMIT = 40

# How to_dict writes the entries: dense (a list of rows), sparse ({"shape", "entries": [[i, j, value], ...]}, the
# nonzeros only, row by row) or auto: sparse for a matrix of more than SPARSE_ABOVE entries (larger than 100 x 100).
MatrixFormat = Literal["dense", "sparse", "auto"]
MATRIX_FORMATS: tuple[MatrixFormat, ...] = ("dense", "sparse", "auto")
SPARSE_ABOVE = 10_000


class LabeledMatrix:
    r"""One matrix of a model, with the labels of its rows and columns.

    Built by :func:`~gearspace.build_model`, read through :class:`~gearspace.Model`
    (``model.A``, ``model["J_x"]``). It holds its entries sparse and builds each dense form on
    first use: :attr:`symbolic` (sympy), :attr:`exact` (sympy rationals), :attr:`numeric`
    (numpy float64, read-only), :attr:`latex` and :meth:`symbolic_strings`. ``numpy.asarray``
    takes it as its numeric array, and a notebook shows it as LaTeX.

    Parameters
    ----------
    name : str
        The matrix's name, one of :data:`~gearspace.MATRIX_NAMES`.
    rows, cols : tuple of str
        The labels: state, coordinate, input, output or constraint ids.
    symbolic : mapping of (int, int) to sympy expression or RationalFunction, or None
        The nonzero symbolic entries by position; ``None`` when not computed.
    exact : mapping of (int, int) to rational, or None
        The nonzero entries at the parameter values; ``None`` without numeric values.
    collect : frozenset of str, optional
        The parameters the compact form collects entries by (all but the teeth counts).
    row_definitions : mapping of int to Definition, optional
        Rows whose compact entries are written over a named determinant (``Delta_1``, ...).

    Examples
    --------
    >>> import gearspace, numpy as np
    >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
    >>> model.M_q
    LabeledMatrix('M_q', 4x4, rows=['w1', 'w4', 'w5', 'fs'], cols=['w1', 'w4', 'w5', 'fs'])
    >>> model.M_q.entry("w1", "w1")
    (J_1*z_is**2 + J_2*z_ip**2)/z_is**2
    >>> np.asarray(model.M_q).shape, model.M_q.numeric.flags.writeable
    ((4, 4), False)
    """

    def __init__(
        self,
        name: str,
        rows: tuple[str, ...],
        cols: tuple[str, ...],
        symbolic: Mapping[tuple[int, int], Any] | None,
        exact: Mapping[tuple[int, int], Any] | None,
        *,
        collect: frozenset[str] = frozenset(),
        row_definitions: Mapping[int, Definition] | None = None,
    ) -> None:
        self.name = name
        self.rows = rows
        self.cols = cols
        self.symbolic_entries = symbolic  # {(i, j): sympy expression or RationalFunction}, None if not computed
        self.exact_entries = exact  # {(i, j): exact rational}, None if no numeric values
        self.collect = collect  # parameters a compact entry is collected by (all but the teeth counts)
        self.row_definitions = row_definitions or {}  # row -> the named denominator of its entries
        self._texts: dict[SymbolicForm, list[list[Text]]] = {}
        self._sparse_texts: dict[SymbolicForm, list[tuple[int, int, Text]]] = {}

    @property
    def shape(self) -> tuple[int, int]:
        """``(len(rows), len(cols))``."""
        return (len(self.rows), len(self.cols))

    @cached_property
    def symbolic(self) -> sympy.ImmutableMatrix | None:
        """The matrix in terms of the parameter symbols (fixed numbers stay numbers).

        Returns
        -------
        sympy.ImmutableSparseMatrix or None
            Each entry one rational function of the parameters (no definitions); ``None`` when
            the model was built with ``symbolic=False``. Built on first access, then cached.

        Examples
        --------
        >>> import gearspace
        >>> gearspace.build_model(gearspace.example("paper_fig3")).J_x.symbolic[3, 0]
        -z_ip/z_is
        """
        if self.symbolic_entries is None:
            return None
        entries = {k: to_sympy(v) for k, v in self.symbolic_entries.items()}
        return sympy.ImmutableSparseMatrix(*self.shape, entries).as_immutable()

    @cached_property
    def exact(self) -> sympy.ImmutableMatrix | None:
        """The numeric matrix as exact rationals (what :attr:`numeric` rounds).

        Returns
        -------
        sympy.ImmutableSparseMatrix or None
            ``None`` when a symbol has no value or the model was built with ``numeric=False``.

        Examples
        --------
        >>> import gearspace
        >>> gearspace.build_model(gearspace.example("paper_fig3")).J_x.exact[3, 0]
        -13/41
        """
        if self.exact_entries is None:
            return None
        entries = {k: v if isinstance(v, sympy.Basic) else QQ.to_sympy(v) for k, v in self.exact_entries.items()}
        return sympy.ImmutableSparseMatrix(*self.shape, entries).as_immutable()

    @cached_property
    def numeric(self) -> np.ndarray | None:
        """The matrix at the parameter values, as float64: each entry the exact one, rounded.

        Returns
        -------
        numpy.ndarray or None
            A read-only array (the same one on every access; ``.copy()`` gives one to change);
            ``None`` when a symbol has no value or the model was built with ``numeric=False``.

        Examples
        --------
        >>> import gearspace
        >>> gearspace.build_model(gearspace.example("paper_fig3")).J_x.numeric[3]
        array([-0.31707317,  0.        ,  0.        ,  0.        ])
        """
        if self.exact_entries is None:
            return None
        out = np.zeros(self.shape, dtype=np.float64)
        for (i, j), v in self.exact_entries.items():
            out[i, j] = float(v)
        out.flags.writeable = False
        return out

    @cached_property
    def _nonzero_exact(self) -> list[tuple[tuple[int, int], Any]] | None:
        """The nonzero exact entries, row by row (sorted by position), from the sparse storage."""
        if self.exact_entries is None:
            return None
        return sorted(((k, v) for k, v in self.exact_entries.items() if v != 0), key=itemgetter(0))

    @cached_property
    def _coordinates(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        nonzero = self._nonzero_exact
        if nonzero is None:
            return None
        count = len(nonzero)
        rows = np.fromiter((k[0] for k, _ in nonzero), dtype=np.int64, count=count)
        cols = np.fromiter((k[1] for k, _ in nonzero), dtype=np.int64, count=count)
        data = np.fromiter((float(v) for _, v in nonzero), dtype=np.float64, count=count)
        return rows, cols, data

    @property
    def sparse(self) -> scipy.sparse.csr_array | None:
        """The numeric matrix as a SciPy sparse array, built from the nonzeros alone (never a dense array).

        Returns
        -------
        scipy.sparse.csr_array or None
            float64, the same numbers as :attr:`numeric` (each exact entry rounded), only the nonzero exact
            entries stored; a new array on every access (free to change). ``None`` when a symbol has no value
            or the model was built with ``numeric=False``.

        Examples
        --------
        >>> import gearspace
        >>> J_x = gearspace.build_model(gearspace.example("paper_fig3")).J_x.sparse
        >>> J_x.shape, J_x.nnz, float(J_x[3, 0])
        ((6, 4), 7, -0.3170731707317073)
        """
        coordinates = self._coordinates
        if coordinates is None:
            return None
        rows, cols, data = coordinates
        return scipy.sparse.csr_array((data.copy(), (rows, cols)), shape=self.shape)

    def entries(
        self, kind: Literal["exact", "numeric", "symbolic"] = "exact", form: SymbolicForm = "compact"
    ) -> list[tuple[int, int, Any]] | None:
        """The nonzero entries as ``(row, column, value)``, row by row, from the sparse storage.

        Parameters
        ----------
        kind : {"exact", "numeric", "symbolic"}
            ``exact``: sympy rationals (as :attr:`exact`); ``numeric``: floats (as :attr:`numeric`);
            ``symbolic``: sympy text in ``form`` (as :meth:`symbolic_strings`; its positions are those of
            the nonzero symbolic entries, which may differ from the numeric ones where a value is 0).
        form : {"compact", "expanded"}
            The symbolic form of ``symbolic`` entries.

        Returns
        -------
        list of (int, int, value) or None
            ``None`` when that part was not computed (or, for ``exact`` and ``numeric``, a value is missing).

        Raises
        ------
        ValueError
            When ``kind`` or ``form`` is not one of the above.

        Examples
        --------
        >>> import gearspace
        >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
        >>> model.J_x.entries()[-1], model.J_x.entries("symbolic")[-1]
        ((5, 3, 1), (5, 3, '1'))
        >>> model.J_x.entries("numeric")[3]
        (3, 0, -0.3170731707317073)
        """
        if kind == "symbolic":
            texts = self.sparse_texts(form)
            return None if texts is None else [(i, j, t.sympy) for i, j, t in texts]
        if kind not in ("exact", "numeric"):
            raise ValueError(f"kind must be one of exact, numeric, symbolic, not {kind!r}")
        nonzero = self._nonzero_exact
        if nonzero is None:
            return None
        if kind == "numeric":
            return [(i, j, float(v)) for (i, j), v in nonzero]
        return [(i, j, v if isinstance(v, sympy.Basic) else QQ.to_sympy(v)) for (i, j), v in nonzero]

    def sparse_texts(self, form: SymbolicForm = "compact") -> list[tuple[int, int, Text]] | None:
        """The nonzero symbolic entries as ``(row, column, Text)``, row by row.

        As :meth:`texts` gives them, without building the dense grid of zeros.

        Parameters
        ----------
        form : {"compact", "expanded"}
            The symbolic form of the texts.

        Returns
        -------
        list of (int, int, Text) or None
            ``None`` without a symbolic model.

        Raises
        ------
        ValueError
            When ``form`` is not one of the symbolic forms.
        """
        if self.symbolic_entries is None:
            return None
        if form not in SYMBOLIC_FORMS:
            raise ValueError(f"symbolic_form must be one of {', '.join(SYMBOLIC_FORMS)}, not {form!r}")
        out = self._sparse_texts.get(form)
        if out is None:
            grid = self._texts.get(form)
            style = Style(form, self.collect)
            out = []
            for (i, j), v in sorted(self.symbolic_entries.items(), key=itemgetter(0)):
                if grid is not None:
                    text = grid[i][j]
                else:
                    text = entry_text(v, style, self.row_definitions.get(i) if form == "compact" else None)
                if text.sympy != "0":
                    out.append((i, j, text))
            self._sparse_texts[form] = out
        return out

    def format_for(self, format: MatrixFormat = "auto") -> Literal["dense", "sparse"]:
        """The format :meth:`to_dict` writes for ``format``: dense or sparse.

        Parameters
        ----------
        format : {"auto", "dense", "sparse"}
            The format asked for; ``auto`` is sparse for more than :data:`SPARSE_ABOVE` (10,000)
            entries (rows x cols), else dense.

        Raises
        ------
        ValueError
            When ``format`` is not dense, sparse or auto.
        """
        if format not in MATRIX_FORMATS:
            raise ValueError(f"format must be one of {', '.join(MATRIX_FORMATS)}, not {format!r}")
        if format == "auto":
            n, m = self.shape
            return "sparse" if n * m > SPARSE_ABOVE else "dense"
        return format

    def __array__(self, dtype: Any = None, copy: bool | None = None) -> np.ndarray:
        """The numeric array, for ``numpy.asarray(matrix)`` and numpy functions (numpy 2 protocol).

        Raises
        ------
        ValueError
            When there is no numeric matrix (a symbol without a value, or ``numeric=False``),
            or when ``copy=False`` asks for another dtype.
        """
        numeric = self.numeric
        if numeric is None:
            raise ValueError(
                f"{self.name} has no numeric values (a symbol has no value, or the model was built with "
                "numeric=False); use .symbolic"
            )
        if dtype is not None and np.dtype(dtype) != numeric.dtype:
            if copy is False:
                raise ValueError(f"{self.name} is float64; converting it to {np.dtype(dtype)} needs a copy")
            return numeric.astype(dtype)
        return numeric.copy() if copy else numeric

    def texts(self, form: SymbolicForm = "compact") -> list[list[Text]] | None:
        """Every entry as sympy text and LaTeX, row by row, in the given symbolic form.

        Parameters
        ----------
        form : {"compact", "expanded"}
            ``compact`` collects each entry by the parameters and writes the rows of A and B
            over the model's definitions; ``expanded`` writes each entry as one fraction.

        Returns
        -------
        list of list of Text or None
            ``None`` when the model was built with ``symbolic=False``.

        Raises
        ------
        ValueError
            When ``form`` is not one of the two.
        """
        if self.symbolic_entries is None:
            return None
        if form not in SYMBOLIC_FORMS:
            raise ValueError(f"symbolic_form must be one of {', '.join(SYMBOLIC_FORMS)}, not {form!r}")
        grid = self._texts.get(form)
        if grid is None:
            style = Style(form, self.collect)
            zero = Text("0", "0")
            n, m = self.shape
            grid = [[zero] * m for _ in range(n)]
            for (i, j), v in self.symbolic_entries.items():
                grid[i][j] = entry_text(v, style, self.row_definitions.get(i) if form == "compact" else None)
            self._texts[form] = grid
        return grid

    def symbolic_strings(self, form: SymbolicForm = "compact") -> list[list[str]] | None:
        """Entries as sympy-readable text, row by row.

        Parameters
        ----------
        form : {"compact", "expanded"}
            As in :meth:`texts`; compact entries of A and B may name the model's definitions.

        Returns
        -------
        list of list of str or None
            ``None`` when the model was built with ``symbolic=False``.

        Raises
        ------
        ValueError
            When ``form`` is not one of the two.

        Examples
        --------
        >>> import gearspace
        >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
        >>> model.A.symbolic_strings()[0][0]
        '(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/Delta_1'
        >>> model.A.symbolic_strings("expanded")[0][0]
        '(-d*z_ip**2 - d_1*z_is**2 - d_2*z_ip**2)/(J_1*z_is**2 + J_2*z_ip**2)'
        """
        grid = self.texts(form)
        return None if grid is None else [[t.sympy for t in row] for row in grid]

    def latex_of(self, form: SymbolicForm = "compact") -> str | None:
        """The matrix in LaTeX (a ``matrix`` environment, ``array`` beyond 10 columns).

        Parameters
        ----------
        form : {"compact", "expanded"}
            As in :meth:`texts`.

        Returns
        -------
        str or None
            ``None`` when the model was built with ``symbolic=False``.

        Raises
        ------
        ValueError
            When ``form`` is not one of the two.
        """
        grid = self.texts(form)
        if grid is None:
            return None
        n, m = self.shape
        if not n or not m:
            return r"\left[\begin{matrix}\end{matrix}\right]"
        environment = "matrix" if m <= 10 else "array"
        columns = "" if m <= 10 else "{" + "c" * m + "}"
        body = r"\\".join(" & ".join(t.latex for t in row) for row in grid)
        return rf"\left[\begin{{{environment}}}{columns}{body}\end{{{environment}}}\right]"

    @property
    def latex(self) -> str | None:
        r"""The matrix in LaTeX, compact form (A and B over the model's definitions).

        Examples
        --------
        >>> import gearspace
        >>> print(gearspace.build_model(gearspace.example("paper_fig3")).C.latex)
        \left[\begin{matrix}1 & 0 & 0 & 0\\0 & 1 & 0 & 0\\0 & 0 & 1 & 0\end{matrix}\right]
        """
        return self.latex_of("compact")

    def _repr_latex_(self) -> str | None:
        """How a notebook (Jupyter, IPython) shows the matrix: its LaTeX, symbolic if computed, else the numbers.

        ``None`` (the repr is shown) beyond LATEX_DISPLAY_LIMIT rows or columns.
        """
        if max(self.shape, default=0) > LATEX_DISPLAY_LIMIT:
            return None
        latex = self.latex
        if latex is None:
            numeric = self.numeric
            if numeric is None:
                return None
            body = r"\\".join(" & ".join(f"{v:.6g}" for v in row) for row in numeric.tolist())
            latex = rf"\left[\begin{{matrix}}{body}\end{{matrix}}\right]"
        return rf"$\displaystyle {latex}$"

    def to_dict(self, form: SymbolicForm = "compact", format: MatrixFormat = "dense") -> dict[str, Any]:
        """The matrix as JSON-ready data: ``rows``, ``cols``, ``format``, ``symbolic``, ``latex``, ``numeric``.

        Parameters
        ----------
        form : {"compact", "expanded"}
            The symbolic form of ``symbolic`` and ``latex`` (see :meth:`texts`).
        format : {"dense", "sparse", "auto"}
            ``dense``: ``symbolic`` and ``numeric`` are lists of rows; ``sparse``: each is
            ``{"shape": [rows, cols], "entries": [[i, j, value], ...]}``, the nonzero entries row by row
            (built from the sparse storage, never a dense array); ``auto``: sparse for more than
            :data:`SPARSE_ABOVE` entries. ``format`` in the answer says which one was written.

        Returns
        -------
        dict
            ``symbolic`` and ``latex`` are ``None`` without a symbolic model, ``numeric`` without numeric
            values. ``latex`` is the whole matrix in either format (LaTeX has no sparse form).

        Raises
        ------
        ValueError
            When ``form`` or ``format`` is not one of the above.

        Examples
        --------
        >>> import gearspace
        >>> data = gearspace.build_model(gearspace.example("paper_fig3")).J_x.to_dict(format="sparse")
        >>> data["format"], data["numeric"]["shape"], data["numeric"]["entries"][:2]
        ('sparse', [6, 4], [[0, 0, 1.0], [1, 1, 1.0]])
        """
        chosen = self.format_for(format)
        latex = self.latex_of(form)
        symbolic: Any
        numeric: Any
        if chosen == "dense":
            values = self.numeric
            symbolic = self.symbolic_strings(form)
            numeric = None if values is None else values.tolist()
        else:
            shape = list(self.shape)
            texts = self.entries("symbolic", form)
            floats = self.entries("numeric")
            symbolic = None if texts is None else {"shape": shape, "entries": [list(e) for e in texts]}
            numeric = None if floats is None else {"shape": shape, "entries": [list(e) for e in floats]}
        return {
            "rows": list(self.rows),
            "cols": list(self.cols),
            "format": chosen,
            "symbolic": symbolic,
            "latex": latex,
            "numeric": numeric,
        }

    def entry(self, row: str, col: str) -> sympy.Expr:
        """The symbolic entry at a labelled row and column.

        Parameters
        ----------
        row, col : str
            Labels from :attr:`rows` and :attr:`cols`.

        Returns
        -------
        sympy.Expr
            One rational function of the parameters (no definitions); ``0`` for a zero entry.

        Raises
        ------
        KeyError
            When ``row`` or ``col`` is not a label of the matrix (the message names it).
        ValueError
            When the model was built with ``symbolic=False``.

        Examples
        --------
        >>> import gearspace
        >>> model = gearspace.build_model(gearspace.example("paper_fig3"))
        >>> model.J_x.entry("w2", "w1")
        -z_ip/z_is
        >>> model.J_x.entry("w9", "w1")
        Traceback (most recent call last):
        ...
        KeyError: "J_x has no row 'w9'; its rows: w1, w4, w5, w2, w3, fs"
        """
        if self.symbolic_entries is None:
            raise ValueError(f"{self.name} has no symbolic entries: the model was built with symbolic=False")
        value = self.symbolic_entries.get((self._index("row", row), self._index("column", col)))
        return sympy.Integer(0) if value is None else to_sympy(value)

    def _index(self, kind: str, label: str) -> int:
        labels = self.rows if kind == "row" else self.cols
        try:
            return labels.index(label)
        except ValueError:
            raise KeyError(
                f"{self.name} has no {kind} {label!r}; its {kind}s: {_abbreviated(labels, 20) or '(none)'}"
            ) from None

    def __repr__(self) -> str:
        rows, cols = (_abbreviated_list(labels) for labels in (self.rows, self.cols))
        return f"LabeledMatrix({self.name!r}, {self.shape[0]}x{self.shape[1]}, rows={rows}, cols={cols})"


def _abbreviated(labels: tuple[str, ...], limit: int) -> str:
    """'a, b, c' or, past ``limit`` labels, 'a, b, ..., z (26)'."""
    if len(labels) <= limit:
        return ", ".join(labels)
    return ", ".join([*labels[: limit - 2], "...", labels[-1]]) + f" ({len(labels)})"


def _abbreviated_list(labels: tuple[str, ...], limit: int = 4) -> str:
    """The labels as "['a', 'b']" or, past ``limit`` labels, "['a', 'b', ..., 'z']"."""
    if len(labels) <= limit:
        return repr(list(labels))
    return "[" + ", ".join([*(repr(x) for x in labels[: limit - 2]), "...", repr(labels[-1])]) + "]"
