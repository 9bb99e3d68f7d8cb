"""JSON and YAML from users' files: nesting bounded, every error at file:line:column.

Python's json and PyYAML read nested values by recursion, so 100,000 `[` (or YAML's `- `)
end in a RecursionError. Here nesting deeper than `limits.NESTING_DEPTH` is refused first,
at the line and column where it goes too deep. `json_locations` maps each value of a JSON
document to where it starts, so a check made on the loaded data (the plan schema) can point
into the file; it is worked out only when there is an error to place.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any

import numpy as np
import yaml

from manualplan import limits
from manualplan.errors import SourceError, position_of

JsonPath = tuple[str | int, ...]

_JSON_STRING = re.compile(r'"(?:[^"\\\n]|\\.)*"')
_NOT_A_BRACKET = re.compile(r"[^\[\]{}]+")
_BRACKETS = re.compile(r'"(?:[^"\\\n]|\\.)*"|[\[\]{}]')


def parse_json(text: str, source: str) -> Any:
    """The JSON value of `text`; a SourceError with the line and a caret if it is not JSON,
    a LimitError at the spot where it nests deeper than the limit."""
    check_json_depth(text, source)
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise SourceError.at_offset(f"not valid JSON: {e.msg}", text=text, offset=e.pos,
                                    source=source) from None


def check_json_depth(text: str, source: str) -> None:
    """Refuse JSON nested deeper than `limits.NESTING_DEPTH`, naming where."""
    limit = limits.NESTING_DEPTH.value()
    brackets = _NOT_A_BRACKET.sub("", _JSON_STRING.sub("", text))
    if len(brackets) <= limit:
        return
    codes = np.frombuffer(brackets.encode("ascii"), dtype=np.uint8)
    steps = np.where((codes == ord("[")) | (codes == ord("{")), 1, -1)
    if int(np.cumsum(steps).max()) <= limit:
        return
    depth = 0
    for m in _BRACKETS.finditer(text):
        token = m.group()
        if token in "[{":
            depth += 1
            if depth > limit:
                _too_deep(text, m.start(), source, limit)
        elif token in "]}":
            depth -= 1


def _too_deep(text: str, offset: int, source: str, limit: int):
    where = position_of(text, offset, source)
    raise limits.LimitError(f"{where}: nested more than {limit:,} levels deep; "
                            f"{limits.NESTING_DEPTH.how_to_raise()}")


# -- where each JSON value is -----------------------------------------------------------

_JSON_TOKEN = re.compile(r'\s*(?:("(?:[^"\\]|\\.)*")|([\[\]{},:])|([^\s\[\]{},:"]+))')


@dataclass(frozen=True)
class JsonLocations:
    """Character offsets in a JSON text: where each value starts, and where each object
    member's key is (for "this key is not allowed")."""

    values: dict[JsonPath, int]
    keys: dict[JsonPath, int]

    def offset(self, path: JsonPath, key: bool = False) -> int:
        """The offset of the value at `path` (or its key), else of its nearest ancestor."""
        table = self.keys if key else self.values
        while path not in table and path:
            path, table = path[:-1], self.values
        return table.get(path, 0)


def json_locations(text: str) -> JsonLocations:
    """Where every value of the (valid, depth-checked) JSON `text` starts."""
    values: dict[JsonPath, int] = {}
    keys: dict[JsonPath, int] = {}
    # Each open container: [path, is_object, current key or index, expecting a key].
    stack: list[list] = []
    pos = 0
    while True:
        m = _JSON_TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            break
        pos = m.end()
        string, punct, start = m.group(1), m.group(2), m.start(m.lastindex)
        top = stack[-1] if stack else None
        if punct in ("]", "}"):
            stack.pop()
            continue
        if punct == ",":
            if top[1]:
                top[3] = True
            else:
                top[2] += 1
            continue
        if punct == ":":
            continue
        if top is not None and top[1] and top[3]:
            top[2], top[3] = json.loads(string), False
            keys[(*top[0], top[2])] = start
            continue
        path: JsonPath = () if top is None else (*top[0], top[2])
        values[path] = start
        if punct == "{":
            stack.append([path, True, None, True])
        elif punct == "[":
            stack.append([path, False, 0, False])
    return JsonLocations(values, keys)


# -- YAML -------------------------------------------------------------------------------

class BoundedSafeLoader(yaml.SafeLoader):
    """PyYAML's safe loader with nesting bounded by `limits.NESTING_DEPTH`."""

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0
        self._limit = limits.NESTING_DEPTH.value()

    def compose_node(self, parent, index):
        """Compose one node, refusing to go deeper than the limit (PyYAML recurses here)."""
        self._depth += 1
        try:
            if self._depth > self._limit:
                raise self._too_deep(self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def fetch_flow_collection_start(self, token_class):
        """Scan a `[` or `{`, refusing to open more than the limit: PyYAML's scanner takes
        time quadratic in the flow nesting, before the composer sees any of it."""
        if self.flow_level >= self._limit:
            raise self._too_deep(self.get_mark())
        super().fetch_flow_collection_start(token_class)

    def _too_deep(self, mark) -> limits.LimitError:
        return limits.LimitError(
            f"{self.name}:{mark.line + 1}:{mark.column + 1}: nested more than "
            f"{self._limit:,} levels deep; {limits.NESTING_DEPTH.how_to_raise()}")


def _loader(text: str, source: str) -> BoundedSafeLoader:
    loader = BoundedSafeLoader(text)
    loader.name = source
    return loader


def compose_yaml(text: str, source: str) -> yaml.Node | None:
    """The YAML node graph of `text` (None for an empty document), errors positioned."""
    loader = _loader(text, source)
    try:
        return loader.get_single_node()
    except yaml.YAMLError as e:
        raise yaml_error(e, text, source) from None
    finally:
        loader.dispose()


def load_yaml(text: str, source: str) -> tuple[Any, yaml.Node | None]:
    """The YAML value of `text` (safe types only) and its node graph, whose marks say where
    each item is for the caller's own checks; errors positioned."""
    loader = _loader(text, source)
    try:
        node = loader.get_single_node()
        return (loader.construct_document(node) if node is not None else None), node
    except yaml.YAMLError as e:
        raise yaml_error(e, text, source) from None
    finally:
        loader.dispose()


def yaml_item_node(node: yaml.Node | None, path: tuple[str | int, ...]) -> yaml.Node | None:
    """The node at `path` (mapping keys and list indexes) under `node`, or the deepest one
    on the way that exists."""
    for part in path:
        if isinstance(node, yaml.MappingNode):
            child = next((v for k, v in node.value if k.value == part), None)
        elif isinstance(node, yaml.SequenceNode) and isinstance(part, int) \
                and part < len(node.value):
            child = node.value[part]
        else:
            child = None
        if child is None:
            return node
        node = child
    return node


def yaml_error(e: yaml.YAMLError, text: str, source: str) -> SourceError:
    """PyYAML's error as a SourceError at its mark (line 1 when it has none)."""
    mark = getattr(e, "problem_mark", None) or getattr(e, "context_mark", None)
    problem = getattr(e, "problem", None) or str(e)
    return SourceError(f"not valid YAML: {problem}", source=source, text=text,
                       line=mark.line + 1 if mark else 1, column=mark.column + 1 if mark else 1)
