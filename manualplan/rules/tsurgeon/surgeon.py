"""Tsurgeon: edit trees where a Tregex pattern matches.

A `Surgery` is a compiled pattern plus operations. `apply` works as Stanford's
`Tsurgeon.processPattern`: find the first match, run the operations on it, match again
on the result, and so on until the pattern no longer matches (or the tree is pruned away,
giving None). A surgery whose pattern keeps matching what its own operations produce
would loop forever in Stanford's Tsurgeon; here it stops with a SurgeryLoopError.

Trees are immutable (`manualplan.trees.Tree`); one application copies the tree into
small mutable nodes (`_Node`, indexed like the tree's preorder so `Match.names` can be
used directly), edits them by identity as Stanford does, and builds a new Tree.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from manualplan.errors import ManualplanError, SourceError, SourcePosition
from manualplan.rules.tsurgeon.ast import (Adjoin, Coindex, CreateSubtree, Delete, Excise,
                                           IfExists, Insert, LiteralNode, Location, Move,
                                           NodeName, Operation, Prune, Relabel, Replace,
                                           TreeLiteral, VariableRef, defined_names,
                                           referenced_names)
from manualplan.rules.tsurgeon.replacement import java_replace_all, quote_java_replacement
from manualplan.trees.tree import Nested, Tree


class SurgeryLoopError(ManualplanError):
    """A surgery whose pattern keeps matching the trees its operations make."""


class SurgeryRuntimeError(SourceError):
    """An operation that cannot be carried out on this tree (Stanford's TsurgeonRuntimeException)."""


@dataclass(frozen=True)
class SurgeryResult:
    """What applying a surgery to a tree gave."""

    tree: Tree | None          # None: the operations pruned the whole tree away
    applications: int          # how many matches the operations were applied to


OnApply = Callable[[Tree, Any, "Tree | None"], None]


@dataclass(frozen=True)
class Surgery:
    """A Tregex pattern and the operations to run at each match."""

    pattern: Any                              # manualplan.rules.tregex.Pattern
    operations: tuple[Operation, ...]
    name: str = "<surgery>"
    # At most this many applications (None: 1000 or 10 per node of the input, the larger).
    max_applications: int | None = None

    @property
    def uses_coindex(self) -> bool:
        """Whether an operation coindexes (it needs the largest index already in the tree,
        read once per application)."""
        return _uses_coindex(self.operations)

    def apply(self, tree: Tree, on_apply: OnApply | None = None, *,
              screened: bool = False) -> SurgeryResult:
        """Apply until the pattern no longer matches; `on_apply(before, match, after)` per step.
        `screened`: the caller has found that `tree` has the labels the pattern needs
        (`Pattern.may_match`), so that is not tested again on it."""
        match = self.pattern.first_match(tree, screened=screened)
        if match is None:
            return SurgeryResult(tree, 0)
        limit = self.max_applications or max(1000, 10 * len(tree))
        size_limit = 10 * len(tree) + 1000
        # Hashes of every tree the pattern matched: meeting one again means a cycle.
        seen = {hash(tree): 0}
        applications = 0
        current = tree
        nodes = _nodes_of(tree)
        while match is not None:
            if applications >= limit or len(current) > size_limit:
                raise self._loop_error(applications, current, None)
            applications += 1
            # `nodes` (mutable copies in preorder) are edited in place; the next round gets
            # the new tree's nodes from building it, not from copying it again.
            result, nodes = _Application(self, current, match, nodes).run()
            if on_apply is not None:
                on_apply(current, match, result)
            if result is None:
                return SurgeryResult(None, applications)
            key = hash(result)
            if key in seen and (seen[key] != applications - 1 or result == current):
                raise self._loop_error(applications, result, seen[key])
            seen[key] = applications
            current = result
            match = self.pattern.first_match(current)
        return SurgeryResult(current, applications)

    def _loop_error(self, applications: int, tree: Tree, same_as: int | None) -> SurgeryLoopError:
        pattern = getattr(self.pattern, "text", None) or repr(self.pattern)
        if same_as is not None:
            how = ("the tree is unchanged by them" if same_as == applications - 1 else
                   f"the tree is the same as after application {same_as}")
            why = f"after {applications} application(s) {how}, so it would match forever"
        else:
            why = (f"the tree keeps matching after {applications} applications "
                   f"(it now has {len(tree)} nodes)")
        shown = tree.to_ptb()
        if len(shown) > 300:
            shown = shown[:300] + " ..."
        return SurgeryLoopError(
            f"{self.name}: surgery would loop forever: pattern {pattern!r} still matches "
            f"after its operations ran; {why}. Make the pattern exclude what the operations "
            f"produce (e.g. add `!< X` or `!>> X`). Tree: {shown}")


def compile_surgery(pattern: Any, operations: Sequence[Operation], name: str = "<surgery>",
                    max_applications: int | None = None) -> Surgery:
    """Check the operations' node names against the pattern's and bundle them.

    A name an operation uses must be bound by the pattern (`=name`) or given to a node by
    an earlier operation's tree literal (`(NP=new ...)`); else a SourceError at the name.
    """
    operations = tuple(operations)
    if not operations:
        raise ManualplanError(f"{name}: a surgery needs at least one operation")
    pattern_names = frozenset(getattr(pattern, "names", ()) or ())
    variables = getattr(pattern, "variables", None)
    created: set[str] = set()

    def check(ops: Iterable[Operation]) -> None:
        for op in ops:
            if isinstance(op, IfExists):
                if op.name.name not in pattern_names:
                    raise _unknown(op.name, pattern_names, name, "`if exists` tests")
                check(op.body)
                continue
            for ref in referenced_names(op):
                if ref.name not in pattern_names and ref.name not in created:
                    raise _unknown(ref, pattern_names | created, name, "the operation uses")
            if isinstance(op, Relabel) and variables is not None:
                for piece in op.pieces:
                    if isinstance(piece, VariableRef) and piece.name not in variables:
                        raise _located(piece.where, name, f"relabel uses the variable "
                                       f"%{{{piece.name}}}, which the pattern does not set",
                                       _expected_variable(variables))
            created.update(defined_names(op))

    check(operations)
    return Surgery(pattern, operations, name, max_applications)


def _uses_coindex(ops: Iterable[Operation]) -> bool:
    return any(isinstance(op, Coindex) or (isinstance(op, IfExists) and _uses_coindex(op.body))
               for op in ops)


def _expected_variable(variables: Iterable[str]) -> str:
    variables = sorted(variables)
    if not variables:
        return "a variable the pattern sets with #n%name (this pattern sets none)"
    return f"one of the pattern's variables: {', '.join(variables)}"


def _unknown(ref: NodeName, known: Iterable[str], surgery: str, verb: str) -> ManualplanError:
    # repr() for names holding invisible characters (a zero-width space looks like nothing).
    shown = f"'{ref.name}'" if ref.name.isprintable() else repr(ref.name)  # see _shown
    return _located(ref.where, surgery, f"{verb} the node {shown}, which the pattern "
                                        f"does not name", _expected_name(known))


def _expected_name(known: Iterable[str]) -> str:
    known = sorted(known)
    if not known:
        return "a node the pattern names with =name (this pattern names none)"
    return f"one of the pattern's names: {', '.join(_shown(n) for n in known)}"


def _shown(name: str) -> str:
    """`name` as written, or its repr when it holds an invisible character: 'p\u200b' must
    not look like the `p` it is not."""
    return name if name.isprintable() else repr(name)


def _located(where: SourcePosition | None, surgery: str, message: str,
             expected: str | None = None) -> ManualplanError:
    """An error at `where`; without one, the message names the surgery (file:rule, file:line).
    (With one, the error's own `file:line:col` and shown line say it already.)"""
    if where is None:
        return ManualplanError(f"{surgery}: {message}" + (f" (expected {expected})" if expected else ""))
    return where.error(message, expected)


def apply_surgeries(tree: Tree, surgeries: Iterable[Surgery]) -> Tree | None:
    """Each surgery in turn on the result of the one before; None once one prunes it all."""
    current: Tree | None = tree
    for surgery in surgeries:
        current = surgery.apply(current).tree
        if current is None:
            return None
    return current


# -- one application ---------------------------------------------------------------------------

class _Node:
    __slots__ = ("label", "kids")

    def __init__(self, label: str, kids: list["_Node"] | None = None):
        self.label = label
        self.kids: list[_Node] = kids if kids is not None else []

    def __repr__(self) -> str:  # for debugging only
        return f"_Node({self.label!r}, {len(self.kids)} kids)"


def _nodes_of(tree: Tree) -> list[_Node]:
    nodes = [_Node(label) for label in tree.labels]
    for node, kids in zip(nodes, tree.children):
        if kids:
            node.kids = [nodes[k] for k in kids]
    return nodes


def _to_tree(root: _Node) -> tuple[Tree, list[_Node]]:
    """The Tree of `root`, and its nodes in preorder (so index i is the Tree's node i)."""
    order: list[_Node] = []
    labels: list[str] = []
    counts: list[int] = []
    try:
        _preorder(root, order, labels, counts)
    except RecursionError:
        order = []
        return Tree(_nested_iteratively(root, order)), order
    return Tree.from_preorder(labels, counts), order


def _preorder(node: _Node, order: list[_Node], labels: list[str], counts: list[int]) -> None:
    # Recursion is the fast way in Python; very deep trees fall back to the loop below.
    order.append(node)
    labels.append(node.label)
    kids = node.kids
    counts.append(len(kids))
    for k in kids:
        _preorder(k, order, labels, counts)


def _nested_iteratively(root: _Node, order: list[_Node]) -> Nested:
    built: dict[int, Nested] = {}
    visited: set[int] = set()
    stack: list[tuple[_Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        if done:
            built[id(node)] = (node.label, [built.pop(id(k)) for k in node.kids])
            continue
        if id(node) in visited:
            # Every operation moves or copies nodes so that each has one parent: a node met
            # twice (or a cycle, which is what sent us here) is a bug, not a user error.
            raise AssertionError(f"surgery left node {node.label!r} in two places")
        visited.add(id(node))
        order.append(node)
        if not node.kids:
            built[id(node)] = node.label
        else:
            stack.append((node, True))
            stack.extend((k, False) for k in reversed(node.kids))
    return built[id(root)]


def _copy(node: _Node) -> _Node:
    top = _Node(node.label)
    stack = [(node, top)]
    while stack:
        old, new = stack.pop()
        new.kids = [_Node(k.label) for k in old.kids]
        stack.extend(zip(old.kids, new.kids))
    return top


def _parent_within(top: _Node, node: _Node) -> _Node:
    stack = [top]
    while stack:
        n = stack.pop()
        for k in n.kids:
            if k is node:
                return n
            stack.append(k)
    raise AssertionError("the node is not under top")


def _dominates_or_is(top: _Node, node: _Node) -> bool:
    stack = [top]
    while stack:
        n = stack.pop()
        if n is node:
            return True
        stack.extend(n.kids)
    return False


_COINDEX = re.compile(r".+?-([0-9]+)\Z", re.DOTALL)


def _keyword(op: Operation) -> str:
    """The operation's name as it is written in Tsurgeon."""
    if isinstance(op, Adjoin):
        return op.kind
    if isinstance(op, Move):
        return "moveprune" if op.prune else "move"
    if isinstance(op, CreateSubtree):
        return "createSubtree"
    if isinstance(op, IfExists):
        return "if not exists" if op.negated else "if exists"
    return type(op).__name__.lower()


class _Failure(Exception):
    """An operation cannot be done; `_Application` adds the surgery, operation and tree."""


class _Application:
    """The operations of a surgery run once, on one match."""

    def __init__(self, surgery: Surgery, tree: Tree, match: Any, nodes: list[_Node]):
        self.surgery, self.tree, self.match = surgery, tree, match
        self.root: _Node | None = nodes[0]
        self.bound = {name: nodes[i] for name, i in match.names.items()}
        self.created: dict[str, _Node] = {}
        self.last_index = self._largest_index(nodes) if surgery.uses_coindex else 0

    @staticmethod
    def _largest_index(nodes: list[_Node]) -> int:
        largest = 0
        for node in nodes:
            m = _COINDEX.match(node.label)
            if m:
                largest = max(largest, int(m.group(1)))
        return largest

    def run(self) -> tuple[Tree | None, list[_Node]]:
        if not self.run_all(self.surgery.operations):
            return None, []
        return _to_tree(self.root)

    def run_all(self, ops: Sequence[Operation]) -> bool:
        """Run `ops` in order; False once the tree is gone."""
        for op in ops:
            try:
                self.root = self.do(op)
            except _Failure as e:
                raise self.failure(op, str(e)) from None
            if self.root is None:
                return False
        return True

    def failure(self, op: Operation, message: str) -> ManualplanError:
        shown = self.tree.to_ptb()
        if len(shown) > 300:
            shown = shown[:300] + " ..."
        text = f"{self.surgery.name}: {_keyword(op)}: {message} (tree: {shown})"
        where = getattr(op, "where", None)
        if where is None:
            return ManualplanError(text)
        return where.error(text, cls=SurgeryRuntimeError)

    # -- helpers ------------------------------------------------------------------------

    def fetch(self, ref: NodeName) -> _Node:
        node = self.created.get(ref.name) or self.bound.get(ref.name)
        if node is None:
            raise _Failure(f"the node '{ref.name}' is not bound in this match (it is under an "
                           f"optional or alternative part of the pattern); guard the operation "
                           f"with `if exists {ref.name}`")
        return node

    def parent_of(self, node: _Node, ref: NodeName, role: str = "") -> tuple[_Node, int]:
        """The parent of `node` in the current tree and its child index; fails for the root."""
        if node is self.root:
            raise _Failure(f"the node '{ref.name}' is the root of the tree, which has no parent"
                           + (f" ({role})" if role else ""))
        found = self._find_parent(node)
        if found is None:
            raise _Failure(f"the node '{ref.name}' is no longer in the tree (an earlier "
                           f"operation removed it)")
        return found

    def _find_parent(self, node: _Node) -> tuple[_Node, int] | None:
        stack = [self.root]
        while stack:
            n = stack.pop()
            for i, k in enumerate(n.kids):
                if k is node:
                    return n, i
                if k.kids:
                    stack.append(k)
        return None

    def require_in_tree(self, node: _Node, ref: NodeName) -> None:
        if node is not self.root:
            self.parent_of(node, ref)

    def instantiate(self, literal: TreeLiteral) -> tuple[_Node, _Node | None]:
        """A fresh copy of a tree literal; its named nodes become available by name."""
        foot: list[_Node] = []

        def build(lit: LiteralNode) -> _Node:
            node = _Node(lit.label, [build(k) for k in lit.children])
            if lit.name is not None:
                self.created[lit.name] = node
            if lit.is_foot:
                foot.append(node)
            return node

        root = build(literal.root)
        return root, (foot[0] if foot else None)

    def locate(self, loc: Location) -> tuple[_Node, int]:
        target = self.fetch(loc.target)
        if loc.relation == ">":
            self.require_in_tree(target, loc.target)
            index = loc.index - 1
            if loc.from_right:
                index = len(target.kids) - index
            return target, index
        parent, i = self.parent_of(target, loc.target, f"for `{loc.text}`")
        return parent, (i if loc.relation == "$+" else i + 1)

    @staticmethod
    def insert_at(parent: _Node, index: int, node: _Node, loc: Location) -> None:
        if index > len(parent.kids):
            raise _Failure(f"`{loc.text}`: '{loc.target.name}' has only {len(parent.kids)} "
                           f"children, so there is no position {index + 1}")
        # Java's Tree.insertDtr puts a negative position first (`>0` acts as `>1`).
        parent.kids.insert(max(index, 0), node)

    # -- the operations -------------------------------------------------------------------

    def do(self, op: Operation) -> _Node | None:
        handler = getattr(self, "do_" + type(op).__name__.lower())
        return handler(op)

    def gone(self, node: _Node) -> bool:
        """True if an earlier operation of this application took `node` out of the tree."""
        return node is not self.root and self._find_parent(node) is None

    def do_prune(self, op: Prune) -> _Node | None:
        for ref in op.targets:
            node = self.fetch(ref)
            if node is self.root:
                return None
            if self.gone(node):
                continue  # already pruned with an ancestor: nothing left to do
            parent, i = self.parent_of(node, ref)
            del parent.kids[i]
            while not parent.kids:
                if parent is self.root:
                    return None
                grand, j = self.parent_of(parent, ref)
                del grand.kids[j]
                parent = grand
        return self.root

    def do_delete(self, op: Delete) -> _Node | None:
        for ref in op.targets:
            node = self.fetch(ref)
            if node is self.root:
                return None
            if self.gone(node):
                continue  # already deleted with an ancestor
            parent, i = self.parent_of(node, ref)
            del parent.kids[i]
        return self.root

    def do_excise(self, op: Excise) -> _Node | None:
        top, bottom = self.fetch(op.top), self.fetch(op.bottom)
        if not _dominates_or_is(top, bottom):
            raise _Failure(f"'{op.top.name}' must be '{op.bottom.name}' or dominate it")
        if top is self.root:
            # Stanford: the excised root's only child becomes the tree; otherwise nothing is left.
            return bottom.kids[0] if len(bottom.kids) == 1 else None
        parent, i = self.parent_of(top, op.top)
        parent.kids[i:i + 1] = list(bottom.kids)
        return self.root

    def do_relabel(self, op: Relabel) -> _Node | None:
        node = self.fetch(op.target)
        if op.regex is None:
            node.label = op.label
            return self.root
        template: list[str] = []
        for piece in op.pieces:
            if isinstance(piece, str):
                template.append(piece)
            elif isinstance(piece, NodeName):
                template.append(quote_java_replacement(self.fetch(piece).label))
            else:
                value = self.match.variables.get(piece.name)
                if value is None:
                    raise _Failure(f"the variable %{{{piece.name}}} is not set in this match")
                template.append(quote_java_replacement(value))
        try:
            node.label = java_replace_all(op.regex, node.label, "".join(template))
        except IndexError as e:
            raise _Failure(f"the replacement refers to a group the regex lacks ({e})") from None
        return self.root

    def do_insert(self, op: Insert) -> _Node | None:
        if isinstance(op.subject, NodeName):
            node = _copy(self.fetch(op.subject))
        else:
            node, _ = self.instantiate(op.subject)
        parent, index = self.locate(op.location)
        self.insert_at(parent, index, node, op.location)
        return self.root

    def do_move(self, op: Move) -> _Node | None:
        node = self.fetch(op.subject)
        old_parent, i = self.parent_of(node, op.subject, "the root cannot be moved")
        del old_parent.kids[i]
        target = self.fetch(op.location.target)
        if _dominates_or_is(node, target):
            raise _Failure(f"cannot move '{op.subject.name}' to `{op.location.text}`: "
                           f"'{op.location.target.name}' is inside the node being moved")
        parent, index = self.locate(op.location)
        self.insert_at(parent, index, node, op.location)
        if op.prune:
            while not old_parent.kids and old_parent is not self.root:
                grand, j = self.parent_of(old_parent, op.subject)
                del grand.kids[j]
                old_parent = grand
        return self.root

    def do_replace(self, op: Replace) -> _Node | None:
        old = self.fetch(op.target)
        if op.node is not None:
            new = [_copy(self.fetch(op.node))]
        else:
            new = [self.instantiate(t)[0] for t in op.trees]
        if old is self.root:
            if len(new) > 1:
                raise _Failure(f"cannot replace the root '{op.target.name}' with {len(new)} "
                               "trees: a tree has one root")
            return new[0]
        parent, i = self.parent_of(old, op.target)
        parent.kids[i:i + 1] = new
        return self.root

    def do_createsubtree(self, op: CreateSubtree) -> _Node | None:
        start = self.fetch(op.start)
        end = self.fetch(op.end) if op.end is not None else start
        parent, _ = self.parent_of(start, op.start)
        if op.end is not None:
            end_parent, _ = self.parent_of(end, op.end)
            if end_parent is not parent:
                raise _Failure(f"'{op.start.name}' and '{op.end.name}' must be sisters "
                               "(children of one node)")
        root, foot = self.instantiate(op.tree)
        kept: list[_Node] = []
        inner: list[_Node] = []
        inside = False
        for child in parent.kids:
            if child is start or child is end:
                inner.append(child)
                if not inside and start is not end:
                    inside = True
                else:
                    inside = False
                    foot.kids = inner
                    kept.append(root)
            elif inside:
                inner.append(child)
            else:
                kept.append(child)
        parent.kids = kept
        return self.root

    def do_adjoin(self, op: Adjoin) -> _Node | None:
        target = self.fetch(op.target)
        place = None if target is self.root else self.parent_of(target, op.target)
        aux, foot = self.instantiate(op.tree)
        if op.kind == "adjoinH":
            foot.kids = list(target.kids)
            target.kids = list(aux.kids)
            return self.root
        if op.kind == "adjoin":
            foot.kids = list(target.kids)
        elif foot is aux:
            return self.root  # adjoinF with a one-node tree: no effect, as in Stanford
        else:
            # adjoinF: the target itself takes the foot's place.
            foot_parent = _parent_within(aux, foot)
            foot_parent.kids[foot_parent.kids.index(foot)] = target
        if place is None:
            return aux
        parent, i = place
        parent.kids[i] = aux
        return self.root

    def do_coindex(self, op: Coindex) -> _Node | None:
        self.last_index += 1
        for ref in op.targets:
            node = self.fetch(ref)
            node.label = f"{node.label}-{self.last_index}"
        return self.root

    def do_ifexists(self, op: IfExists) -> _Node | None:
        if (op.name.name in self.match.names) != op.negated:
            if not self.run_all(op.body):
                return None
        return self.root
