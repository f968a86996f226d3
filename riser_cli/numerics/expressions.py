"""A safe arithmetic expression language for dependent random variables.

Monte Carlo cases define a variable as an expression of others plus noise, as Wang, Zhou & Hu
(2025, Table 7) do for the peak period: ``1.1 * environment.waves.height + normal(0, 1)``.
Expressions are parsed with :mod:`ast` and checked against a whitelist; nothing is ever passed
to ``eval``. Allowed:

- numbers, ``+ - * / **``, unary ``-`` and ``+``, parentheses;
- names: dotted case paths (``environment.waves.height``, ``riser.sections[2].drag_coefficient``)
  or plain labels (``Hs``);
- functions ``sqrt``, ``exp``, ``log`` (natural), ``log10``, ``abs``, ``min(a, b)``,
  ``max(a, b)``;
- noise ``normal(mean, std)`` and ``uniform(low, high)``: each call takes one column of uniform
  numbers from the sampling design (in the order the calls appear in the text), so that the whole
  sample is reproducible from the design alone.

Evaluation is vectorised: names map to arrays of one value per sample.
"""

from __future__ import annotations

import ast
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

#: Longest expression accepted [characters].
MAX_LENGTH = 1000
#: Deepest nesting of operations accepted (``-(-(-x))`` is 3 deep); deeper trees would exhaust
#: the recursion of the parser and of the evaluation.
MAX_DEPTH = 50

_FUNCTIONS = {
    "sqrt": (1, np.sqrt),
    "exp": (1, np.exp),
    "log": (1, np.log),
    "log10": (1, np.log10),
    "abs": (1, np.abs),
    "min": (2, np.minimum),
    "max": (2, np.maximum),
}
_NOISE = {"normal": 2, "uniform": 2}
_BINARY = {
    ast.Add: np.add,
    ast.Sub: np.subtract,
    ast.Mult: np.multiply,
    ast.Div: np.divide,
    ast.Pow: np.power,
}
_UNARY = {ast.USub: np.negative, ast.UAdd: np.positive}


class ExpressionError(ValueError):
    """An expression that is not allowed or cannot be read.

    Attributes
    ----------
    column : int or None
        0-based position in the text of the offending part, when known.
    """

    def __init__(self, message: str, column: int | None = None):
        super().__init__(message)
        self.column = column


@dataclass(frozen=True)
class Expression:
    """A parsed, whitelisted expression.

    Attributes
    ----------
    text : str
        The source text.
    names : tuple of str
        Names it reads (dotted paths or labels), each once, in order of appearance.
    noise_draws : int
        Number of ``normal``/``uniform`` calls: the design columns it consumes.
    """

    text: str
    names: tuple[str, ...]
    noise_draws: int
    _tree: ast.expr

    def evaluate(
        self, values: Mapping[str, np.ndarray | float], noise: np.ndarray | None = None
    ) -> np.ndarray:
        """Value of the expression for every sample.

        Parameters
        ----------
        values : mapping
            Array (one value per sample) or scalar for every name in :attr:`names`.
        noise : ndarray, shape (n, noise_draws)
            Uniform numbers in (0, 1), one column per noise call.

        Returns
        -------
        ndarray
            One value per sample (a 0-d array when every input is a scalar and there is no
            noise); NaN or infinite where the arithmetic leaves the real numbers (``log(-1)``).

        Raises
        ------
        ExpressionError
            A noise call with a negative standard deviation or low above high.
        """
        if self.noise_draws:
            if noise is None or np.ndim(noise) != 2 or noise.shape[1] != self.noise_draws:
                raise ValueError(f"{self.text!r} needs {self.noise_draws} noise columns")
        state = {"column": 0}
        with np.errstate(all="ignore"):
            return np.asarray(_eval(self._tree, values, noise, state), dtype=float)


def path_of(node: ast.expr) -> str | None:
    """Dotted path of a Name / Attribute / integer Subscript chain, or None."""
    if isinstance(node, ast.Name):
        return node.id
    if isinstance(node, ast.Attribute):
        base = path_of(node.value)
        return None if base is None else f"{base}.{node.attr}"
    if isinstance(node, ast.Subscript):
        base = path_of(node.value)
        index = node.slice
        if (
            base is not None
            and isinstance(index, ast.Constant)
            and isinstance(index.value, int)
            and not isinstance(index.value, bool)
            and index.value >= 0
        ):
            return f"{base}[{index.value}]"
    return None


def parse(text: str) -> Expression:
    """Parse and check ``text``.

    Raises
    ------
    ExpressionError
        On a syntax error or any construct outside the whitelist, with its position.
    """
    if not isinstance(text, str) or not text.strip():
        raise ExpressionError("the expression is empty")
    if len(text) > MAX_LENGTH:
        raise ExpressionError(
            f"the expression is {len(text)} characters long (at most {MAX_LENGTH})"
        )
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        column = (exc.offset - 1) if exc.offset else None
        raise ExpressionError(f"cannot read the expression: {exc.msg}", column) from None
    except (RecursionError, MemoryError):
        raise ExpressionError(_too_deep()) from None
    _check_depth(tree.body)
    names: list[str] = []
    draws = _check(tree.body, names)
    return Expression(
        text=text, names=tuple(dict.fromkeys(names)), noise_draws=draws, _tree=tree.body
    )


def _too_deep() -> str:
    return f"the expression nests operations deeper than {MAX_DEPTH} levels; simplify it"


def _check_depth(root: ast.expr) -> None:
    """Refuse trees deeper than :data:`MAX_DEPTH` (walked without recursion)."""
    stack: list[tuple[ast.AST, int]] = [(root, 1)]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise ExpressionError(_too_deep(), _where(node))
        stack.extend((child, depth + 1) for child in ast.iter_child_nodes(node))


def _constant(node: ast.expr) -> float | None:
    """Value of a number written as a constant (``5``, ``-5``, ``+0.5``), else None."""
    sign = 1.0
    while isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY:
        sign = -sign if isinstance(node.op, ast.USub) else sign
        node = node.operand
    if isinstance(node, ast.Constant) and isinstance(node.value, int | float):
        if not isinstance(node.value, bool):
            return sign * float(node.value)
    return None


def _noise_problem(func: str, args: list[ast.expr]) -> str | None:
    """Why constant noise parameters are meaningless (a negative std, low above high)."""
    a, b = (_constant(arg) for arg in args)
    if func == "normal" and b is not None and b < 0:
        return f"normal(mean, std) needs std >= 0, got {b:g}"
    if func == "uniform" and a is not None and b is not None and a > b:
        return f"uniform(low, high) needs low <= high, got {a:g} > {b:g}"
    return None


def _where(node: ast.AST) -> int | None:
    return getattr(node, "col_offset", None)


def _check(node: ast.expr, names: list[str]) -> int:
    """Validate ``node``; collect names; return the number of noise calls below it."""
    if isinstance(node, ast.Constant):
        if isinstance(node.value, bool) or not isinstance(node.value, int | float):
            raise ExpressionError(f"only numbers are allowed, not {node.value!r}", _where(node))
        return 0
    path = path_of(node)
    if path is not None:
        if path in _FUNCTIONS or path in _NOISE:
            raise ExpressionError(
                f"{path!r} is a function: call it, e.g. {path}(...)", _where(node)
            )
        names.append(path)
        return 0
    if isinstance(node, ast.BinOp):
        if type(node.op) not in _BINARY:
            raise ExpressionError(
                f"operator {type(node.op).__name__} is not allowed (use + - * / **)", _where(node)
            )
        return _check(node.left, names) + _check(node.right, names)
    if isinstance(node, ast.UnaryOp):
        if type(node.op) not in _UNARY:
            raise ExpressionError("only unary - and + are allowed", _where(node))
        return _check(node.operand, names)
    if isinstance(node, ast.Call):
        func = node.func.id if isinstance(node.func, ast.Name) else None
        if node.keywords:
            raise ExpressionError("keyword arguments are not allowed", _where(node))
        if func in _FUNCTIONS or func in _NOISE:
            arity = _FUNCTIONS[func][0] if func in _FUNCTIONS else _NOISE[func]
            if len(node.args) != arity:
                raise ExpressionError(
                    f"{func}() takes {arity} argument{'s' if arity > 1 else ''}, "
                    f"got {len(node.args)}",
                    _where(node),
                )
            if func in _NOISE:
                problem = _noise_problem(func, node.args)
                if problem:
                    raise ExpressionError(problem, _where(node))
            inner = sum(_check(arg, names) for arg in node.args)
            return inner + (1 if func in _NOISE else 0)
        allowed = ", ".join(sorted([*_FUNCTIONS, *_NOISE]))
        shown = ast.unparse(node.func)
        raise ExpressionError(
            f"function {shown!r} is not allowed (allowed: {allowed})", _where(node)
        )
    raise ExpressionError(
        f"{ast.unparse(node)!r} is not allowed here (numbers, names, + - * / **, parentheses "
        "and the listed functions only)",
        _where(node),
    )


def _eval(node: ast.expr, values, noise, state) -> np.ndarray | float:
    if isinstance(node, ast.Constant):
        if not isinstance(node.value, int | float):  # rejected by _check already
            raise ExpressionError(f"only numbers are allowed, not {node.value!r}", _where(node))
        return float(node.value)
    path = path_of(node)
    if path is not None:
        return values[path]
    if isinstance(node, ast.BinOp):
        return _BINARY[type(node.op)](
            _eval(node.left, values, noise, state), _eval(node.right, values, noise, state)
        )
    if isinstance(node, ast.UnaryOp):
        return _UNARY[type(node.op)](_eval(node.operand, values, noise, state))
    assert isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
    func = node.func.id
    args = [_eval(arg, values, noise, state) for arg in node.args]
    if func in _FUNCTIONS:
        return _FUNCTIONS[func][1](*args)
    u = noise[:, state["column"]]
    state["column"] += 1
    if func == "normal":
        mean, std = args
        if np.any(np.asarray(std) < 0):
            raise ExpressionError(f"normal(mean, std) got a negative std in {ast.unparse(node)}")
        from scipy.special import ndtri  # here: scipy.special is slow to import

        return mean + std * ndtri(u)
    low, high = args
    if np.any(np.asarray(low) > np.asarray(high)):
        raise ExpressionError(f"uniform(low, high) got low above high in {ast.unparse(node)}")
    return low + (high - low) * u
