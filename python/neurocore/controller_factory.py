"""Controllers written in Python that a scenario file names by their factory::

    [controller]
    type = "python"
    factory = "my_package.controllers:make"   # module:attribute, like an entry point
    args = { kp = 100.0, kd = 20.0 }          # optional: the factory's keyword arguments

The factory is called with ``args`` as keyword arguments and must return a
:class:`neurocore.PythonController` (an instance of it or of a subclass). Loading such a file
imports the module and calls the factory: it runs that code, so a scenario file is data only
as long as it names no factory, and loading one that does is refused unless asked for
(``Scenario.from_toml(path, allow_code=True)``, ``neurocore simulate --config FILE
--allow-code``). The module is imported as ``import`` finds it (installed, or on
``PYTHONPATH``); the scenario file's folder is not searched.

A controller made by :func:`controller_from_factory` (which loading calls) keeps its factory
and arguments, so a scenario holding it writes them back (``Scenario.to_toml``); a
PythonController built in code otherwise has no file form, and writing its scenario is refused.
"""

from __future__ import annotations

import copy
import datetime
import importlib
import re
import weakref
from typing import Any, Dict, Mapping, Optional, Tuple

from neurocore import _core

__all__ = ["check_table", "controller_from_factory", "factory_of", "from_table", "to_table"]

#: ``package.module:attribute``, the attribute possibly dotted (``module:Class.make``)
_NAME = r"[A-Za-z_]\w*(?:\.[A-Za-z_]\w*)*"
FACTORY_FORM = re.compile(rf"^({_NAME}):({_NAME})$")
#: the keys of a ``type = "python"`` controller table besides ``type``
KEYS = ("factory", "args")
#: the option that lets loading run code, as the error names it
ALLOW = ("load it with Scenario.from_toml(path, allow_code=True) (from_toml_string(text, "
         "allow_code=True)), or run it with neurocore simulate --config FILE --allow-code")

# the controllers controller_from_factory made: id(object) -> (a weak reference to it,
# factory, args), for as long as the object lives (a scenario and its copies hold the object
# itself). Keyed by id, not by the object: a subclass that defines __eq__ without __hash__ is
# unhashable, and one whose __eq__ compares gains would find another controller's record.
_MADE: Dict[int, Tuple["weakref.ref[Any]", str, Dict[str, Any]]] = {}


def _remember(made: Any, factory: str, args: Dict[str, Any]) -> None:
    key = id(made)
    _MADE[key] = (weakref.ref(made), factory, args)
    weakref.finalize(made, _MADE.pop, key, None)  # gone with the object, before its id is reused


def _check_factory(factory: Any, where: str) -> Tuple[str, str]:
    if not isinstance(factory, str):
        raise ValueError(f"{where}.factory must be a string 'package.module:function', got "
                         f"{factory!r}")
    match = FACTORY_FORM.match(factory)
    if match is None:
        raise ValueError(f"{where}.factory = {factory!r}: expected 'package.module:function' "
                         "(a module to import, a colon, the name of the factory in it)")
    return match.group(1), match.group(2)


def _check_args(args: Any, where: str) -> Dict[str, Any]:
    if args is None:
        return {}
    if not isinstance(args, Mapping) or not all(isinstance(k, str) for k in args):
        raise ValueError(f"{where}.args must be a table of keyword arguments (names to "
                         f"values), got {args!r}")
    return copy.deepcopy(dict(args))  # the record is not changed by the caller's dict


def resolve(factory: str, where: str = "controller", what: Optional[str] = None) -> Any:
    """The callable ``factory`` names (``"package.module:make"``, the attribute may be dotted),
    imported as ``import`` finds it. This runs the module's code: call it for code you trust.
    ValueError naming ``where`` (or starting with ``what``), the factory and what went wrong: a
    malformed name, a module that does not import, a missing attribute, something that is not
    callable. The scenario files and ``neurocore study benchmark --controller`` both load
    their factories here."""
    module_name, attribute = _check_factory(factory, where)
    what = what or f"{where}.factory = {factory!r}"
    try:
        module = importlib.import_module(module_name)
    except ModuleNotFoundError as err:
        if err.name is not None and (module_name == err.name or
                                     module_name.startswith(err.name + ".")):
            raise ValueError(f"{what}: no module named {err.name!r} (the module must be "
                             "importable: installed, or on PYTHONPATH)") from None
        raise ValueError(f"{what}: importing {module_name!r} failed: {err}") from err
    except Exception as err:  # the module's own code raised
        raise ValueError(f"{what}: importing {module_name!r} raised "
                         f"{type(err).__name__}: {err}") from err
    target: Any = module
    for i, part in enumerate(attribute.split(".")):
        if not hasattr(target, part):
            owner = ".".join([module_name] + attribute.split(".")[:i]) if i else module_name
            raise ValueError(f"{what}: {owner!r} has no attribute {part!r}")
        target = getattr(target, part)
    if not callable(target):
        raise ValueError(f"{what}: {attribute!r} is a {type(target).__name__}, not a "
                         "callable factory")
    return target


def controller_from_factory(factory: str, args: Optional[Mapping[str, Any]] = None,
                            where: str = "controller"):
    """Import ``factory``'s module (``"package.module:make"``), call the factory with ``args``
    as keyword arguments and return the PythonController it makes, remembered with its factory
    and arguments (:func:`factory_of`) so that a scenario holding it can be written. This runs
    the module's code and the factory's: call it for code you trust. ValueError naming
    ``where``, the factory and what went wrong: the errors of :func:`resolve`, a factory that
    raises, or returns something other than a PythonController."""
    target = resolve(factory, where)
    args = _check_args(args, where)
    what = f"{where}.factory = {factory!r}"
    try:
        made = target(**args)
    except Exception as err:
        call = f"{factory}({', '.join(f'{k}={v!r}' for k, v in args.items())})"
        raise ValueError(f"{what}: {call} raised {type(err).__name__}: {err}") from err
    if not isinstance(made, _core.PythonController):
        raise ValueError(f"{what}: the factory returned a {type(made).__qualname__}, not a "
                         "neurocore.PythonController")
    _remember(made, factory, args)
    return made


def factory_of(controller) -> Optional[Tuple[str, Dict[str, Any]]]:
    """(factory, args) of a controller :func:`controller_from_factory` made, else None."""
    found = _MADE.get(id(controller))
    if found is None or found[0]() is not controller:
        return None
    return found[1], copy.deepcopy(found[2])


def check_table(table: Mapping[str, Any], where: str = "controller") -> Tuple[str, dict]:
    """(factory, args) of a ``type = "python"`` table (its ``type`` taken out), checked without
    importing anything: its keys, the factory's form, args a table. ValueError otherwise."""
    for key in table:
        if key not in KEYS:
            raise ValueError(f"unknown key '{where}.{key}' (a type = \"python\" controller has "
                             f"{', '.join(KEYS)})")
    if "factory" not in table:
        raise ValueError(f"{where}: a type = \"python\" controller needs factory = "
                         "'package.module:function'")
    factory = table["factory"]
    _check_factory(factory, where)
    return factory, _check_args(table.get("args"), where)


def from_table(table: Mapping[str, Any], where: str = "controller",
               allow_code: bool = False):
    """The controller of a ``type = "python"`` table (its ``type`` taken out): the factory's,
    called only with ``allow_code``; ValueError naming the factory and the option otherwise."""
    factory, args = check_table(table, where)
    if not allow_code:
        raise ValueError(f"{where}.factory = {factory!r} names Python code, which loading "
                         "would import and run; refused, as loading runs no code unless asked: "
                         f"if you trust it, {ALLOW}")
    return controller_from_factory(factory, args, where)


_TOML_SCALARS = (str, int, float, bool, datetime.date, datetime.time, datetime.datetime)


def _writable(value: Any) -> bool:
    if isinstance(value, _TOML_SCALARS):
        return True
    if isinstance(value, (list, tuple)):
        return all(_writable(v) for v in value)
    if isinstance(value, Mapping):
        return all(isinstance(k, str) and _writable(v) for k, v in value.items())
    return False


def to_table(controller, where: str = "controller") -> Dict[str, Any]:
    """The ``[controller]`` table of a PythonController a factory made: ``type = "python"``,
    its ``factory`` and ``args`` (left out when empty). ValueError for one built in code (it
    has no file form) or whose arguments TOML cannot hold."""
    found = factory_of(controller)
    if found is None:
        raise ValueError(
            f"{where}: a PythonController ({type(controller).__qualname__}) is code, which a "
            "scenario file does not hold: such a scenario (and a result of it) cannot be "
            "written; a controller made by a factory can be (type = \"python\", factory = "
            "'package.module:function': build it with neurocore.controller_factory."
            "controller_from_factory), and SimResult.to_pandas() and to_xarray() keep the "
            "arrays of any run")
    factory, args = found
    for key, value in args.items():
        if not _writable(value):
            raise ValueError(f"{where}.args.{key} = {value!r}: a scenario file cannot hold a "
                             f"{type(value).__name__} (TOML holds strings, numbers, booleans, "
                             "dates, arrays and tables)")
    return {"type": "python", "factory": factory, **({"args": args} if args else {})}
