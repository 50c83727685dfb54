"""The Curve and Surface menus: core.ops along one axis, one undo step each."""
