"""Horizontal markovization: n-ary rules as chains of binary ones, and back.

`A -> C0 C1 C2 C3` becomes `A -> C0 @A|C0`, `@A|C0 -> C1 @A|C0_C1`,
`@A|C0_C1 -> C2 C3` with h = 2: an intermediate symbol remembers only the last `h`
siblings already generated, which is what lets the grammar generalize to sibling
sequences it never saw (K&M 2003, section 2).
"""

from __future__ import annotations

from manualplan.trees import Nested

INTERMEDIATE = "@"


def binarize(tree: Nested, h: int = 2) -> Nested:
    if isinstance(tree, str):
        return tree
    label, kids = tree
    kids = [binarize(k, h) for k in kids]
    if len(kids) <= 2:
        return (label, kids)
    names = [k if isinstance(k, str) else k[0] for k in kids]
    # Built right to left: the last intermediate node holds the final two children.
    node: Nested = (_intermediate(label, names[:len(kids) - 2], h), kids[-2:])
    for i in range(len(kids) - 3, 0, -1):
        node = (_intermediate(label, names[:i], h), [kids[i], node])
    return (label, [kids[0], node])


def _intermediate(parent: str, generated: list[str], h: int) -> str:
    context = generated[-h:] if h > 0 else []
    return f"{INTERMEDIATE}{parent}|{'_'.join(context)}"


def unbinarize(tree: Nested) -> Nested:
    """Splice every intermediate (`@...`) node into its parent."""
    if isinstance(tree, str):
        return tree
    label, kids = tree
    out: list[Nested] = []
    for k in kids:
        k = unbinarize(k)
        if not isinstance(k, str) and k[0].startswith(INTERMEDIATE):
            out.extend(k[1])
        else:
            out.append(k)
    return (label, out)
