"""Tregex relations as candidate generators over the flat `Tree` arrays.

`candidates(op, index)` returns a function `(tree, node) -> iterable of node indices`: the
nodes `m` for which `node OP m` holds, in the order Tregex visits them (preorder, or the
walk outward from `node` for upward and chain relations). Everything is answered from the
tree's flat arrays; the head table is built once per tree and cached on it.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from manualplan.errors import ManualplanError
from manualplan.trees.heads import head_child
from manualplan.trees.tree import Tree

Candidates = Callable[[Tree, int], Iterable[int]]
_EMPTY: tuple[int, ...] = ()


# -- the relations ----------------------------------------------------------------------

def _children(t: Tree, n: int):
    return t.children[n]


def _parent(t: Tree, n: int):
    p = t.parent[n]
    return (p,) if p >= 0 else _EMPTY


def _descendants(t: Tree, n: int):
    return range(n + 1, t.end[n])


def _ancestors(t: Tree, n: int):
    parent = t.parent
    p = parent[n]
    while p >= 0:
        yield p
        p = parent[p]


def _sisters(t: Tree, n: int):
    p = t.parent[n]
    if p < 0:
        return _EMPTY
    return [k for k in t.children[p] if k != n]


def _next_sister(t: Tree, n: int):
    p = t.parent[n]
    if p < 0:
        return _EMPTY
    kids, i = t.children[p], t.child_index[n]
    return (kids[i + 1],) if i + 1 < len(kids) else _EMPTY


def _previous_sister(t: Tree, n: int):
    p = t.parent[n]
    if p < 0:
        return _EMPTY
    i = t.child_index[n]
    return (t.children[p][i - 1],) if i > 0 else _EMPTY


def _right_sisters(t: Tree, n: int):
    # Tregex walks these from the far end back towards n.
    p = t.parent[n]
    return t.children[p][:t.child_index[n]:-1] if p >= 0 else _EMPTY


def _left_sisters(t: Tree, n: int):
    p = t.parent[n]
    return t.children[p][:t.child_index[n]] if p >= 0 else _EMPTY


def _immediately_following(t: Tree, n: int):
    # The nodes starting right after n: the next leaf and its ancestors that start there.
    pos = t.leaf_hi[n] + 1
    if pos >= len(t.leaf_nodes):
        return _EMPTY
    node = t.leaf_nodes[pos]
    chain = [node]
    parent, leaf_lo = t.parent, t.leaf_lo
    p = parent[node]
    while p >= 0 and leaf_lo[p] == pos:
        chain.append(p)
        p = parent[p]
    chain.reverse()  # preorder: outermost first
    return chain


def _immediately_preceding(t: Tree, n: int):
    pos = t.leaf_lo[n] - 1
    if pos < 0:
        return _EMPTY
    node = t.leaf_nodes[pos]
    chain = [node]
    parent, leaf_hi = t.parent, t.leaf_hi
    p = parent[node]
    while p >= 0 and leaf_hi[p] == pos:
        chain.append(p)
        p = parent[p]
    chain.reverse()
    return chain


def _following(t: Tree, n: int):
    # Tregex's order: the right sisters of the highest ancestor first (each subtree in
    # preorder), then those of lower ones, n's own right sisters last.
    end, parent, children, child_index = t.end, t.parent, t.children, t.child_index
    levels = []
    cur, p = n, parent[n]
    while p >= 0:
        levels.append(children[p][child_index[cur] + 1:])
        cur, p = p, parent[p]
    out: list[int] = []
    for sisters in reversed(levels):
        for s in sisters:
            out.extend(range(s, end[s]))
    return out


def _preceding(t: Tree, n: int):
    # Mirror of _following: the highest ancestor's left sisters first, nearest first.
    end, parent, children, child_index = t.end, t.parent, t.children, t.child_index
    levels = []
    cur, p = n, parent[n]
    while p >= 0:
        levels.append(children[p][:child_index[cur]])
        cur, p = p, parent[p]
    out: list[int] = []
    for sisters in reversed(levels):
        for s in reversed(sisters):
            out.extend(range(s, end[s]))
    return out


def _first_child(t: Tree, n: int):
    kids = t.children[n]
    return kids[:1]


def _last_child(t: Tree, n: int):
    kids = t.children[n]
    return kids[-1:]


def _parent_if_first(t: Tree, n: int):
    p = t.parent[n]
    return (p,) if p >= 0 and t.child_index[n] == 0 else _EMPTY


def _parent_if_last(t: Tree, n: int):
    p = t.parent[n]
    return (p,) if p >= 0 and t.child_index[n] == len(t.children[p]) - 1 else _EMPTY


def _only_child(t: Tree, n: int):
    kids = t.children[n]
    return kids if len(kids) == 1 else _EMPTY


def _parent_if_only(t: Tree, n: int):
    p = t.parent[n]
    return (p,) if p >= 0 and len(t.children[p]) == 1 else _EMPTY


def _unary_chain_down(t: Tree, n: int):
    children = t.children
    kids = children[n]
    while len(kids) == 1:
        n = kids[0]
        yield n
        kids = children[n]


def _unary_chain_up(t: Tree, n: int):
    parent, children = t.parent, t.children
    p = parent[n]
    while p >= 0 and len(children[p]) == 1:
        yield p
        p = parent[p]


def _leftmost_descendants(t: Tree, n: int):
    children = t.children
    kids = children[n]
    while kids:
        n = kids[0]
        yield n
        kids = children[n]


def _rightmost_descendants(t: Tree, n: int):
    children = t.children
    kids = children[n]
    while kids:
        n = kids[-1]
        yield n
        kids = children[n]


def _leftmost_ancestors(t: Tree, n: int):
    parent, child_index = t.parent, t.child_index
    p = parent[n]
    while p >= 0 and child_index[n] == 0:
        yield p
        n, p = p, parent[p]


def _rightmost_ancestors(t: Tree, n: int):
    parent, child_index, children = t.parent, t.child_index, t.children
    p = parent[n]
    while p >= 0 and child_index[n] == len(children[p]) - 1:
        yield p
        n, p = p, parent[p]


def _self_and_children(t: Tree, n: int):
    return (n,) + t.children[n]


def _self(t: Tree, n: int):
    return (n,)


def _everything(t: Tree, n: int):
    return range(len(t.labels))


def _leaves_under(t: Tree, n: int):
    if not t.children[n]:
        return _EMPTY
    return t.leaf_nodes[t.leaf_lo[n]:t.leaf_hi[n] + 1]


def _head(t: Tree, n: int):
    h = head_child(t, n)
    return (h,) if h >= 0 else _EMPTY


def _headed_parent(t: Tree, n: int):
    p = t.parent[n]
    return (p,) if p >= 0 and head_child(t, p) == n else _EMPTY


def _head_chain_down(t: Tree, n: int):
    h = head_child(t, n)
    while h >= 0:
        yield h
        h = head_child(t, h)


def _head_chain_up(t: Tree, n: int):
    parent = t.parent
    p = parent[n]
    while p >= 0 and head_child(t, p) == n:
        yield p
        n, p = p, parent[p]


SIMPLE: dict[str, Candidates] = {
    "<": _children, ">": _parent, "<<": _descendants, ">>": _ancestors,
    "$": _sisters, "$+": _next_sister, "$.": _next_sister, "$-": _previous_sister,
    "$,": _previous_sister, "$++": _right_sisters, "$..": _right_sisters,
    "$--": _left_sisters, "$,,": _left_sisters,
    ".": _immediately_following, ",": _immediately_preceding, "..": _following, ",,": _preceding,
    "<,": _first_child, "<-": _last_child, ">,": _parent_if_first, ">-": _parent_if_last,
    "<:": _only_child, ">:": _parent_if_only, "<<:": _unary_chain_down, ">>:": _unary_chain_up,
    "<<,": _leftmost_descendants, "<<-": _rightmost_descendants,
    ">>,": _leftmost_ancestors, ">>-": _rightmost_ancestors,
    "<=": _self_and_children, "==": _self, ":": _everything, "<<<": _leaves_under,
    "<#": _head, ">#": _headed_parent, "<<#": _head_chain_down, ">>#": _head_chain_up,
}


def _ith_child(i: int) -> Candidates:
    k = i - 1 if i > 0 else i

    def ith_child(t: Tree, n: int):
        kids = t.children[n]
        return (kids[k],) if -len(kids) <= k < len(kids) else _EMPTY
    return ith_child


def _parent_if_ith(i: int) -> Candidates:
    def parent_if_ith(t: Tree, n: int):
        p = t.parent[n]
        if p < 0:
            return _EMPTY
        pos = t.child_index[n]
        if i > 0:
            return (p,) if pos == i - 1 else _EMPTY
        return (p,) if pos - len(t.children[p]) == i else _EMPTY
    return parent_if_ith


def _ith_leaf(i: int) -> Candidates:
    def ith_leaf(t: Tree, n: int):
        if not t.children[n]:
            return _EMPTY
        lo, hi = t.leaf_lo[n], t.leaf_hi[n]
        pos = lo + i - 1 if i > 0 else hi + i + 1
        return (t.leaf_nodes[pos],) if lo <= pos <= hi else _EMPTY
    return ith_leaf


def candidates(op: str, index: int | None = None) -> Candidates:
    if index is None:
        try:
            return SIMPLE[op]
        except KeyError:
            raise ManualplanError(f"unknown Tregex relation {op!r}") from None
    if op == "<":
        return _ith_child(index)
    if op == ">":
        return _parent_if_ith(index)
    if op == "<<<":
        return _ith_leaf(index)
    raise ManualplanError(f"relation {op!r} takes no number")


def chain_candidates(op: str, link_ok: Callable[[Tree, int], bool]) -> Candidates:
    """`<+(C)`, `>+(C)`, `.+(C)`, `,+(C)`: `m` is reached from `n` by one step of the base
    relation through any number of intermediate nodes whose labels pass `link_ok`."""
    step = {"<+": _children, ">+": _parent, ".+": _immediately_following,
            ",+": _immediately_preceding}[op]

    def chain(t: Tree, n: int):
        seen = set()
        stack = list(reversed(tuple(step(t, n))))
        while stack:
            m = stack.pop()
            if m in seen:
                continue
            seen.add(m)
            yield m
            if link_ok(t, m):
                stack.extend(reversed(tuple(step(t, m))))
    return chain
