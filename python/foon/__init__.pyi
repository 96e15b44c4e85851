"""Type stubs of the foon package (the native module foon._foon)."""

import os
from typing_extensions import disjoint_base
from typing import final, Any, Callable, Dict, Iterator, List, Literal, Mapping, Optional, Sequence, Tuple, Union

__version__: str
ALGORITHMS: List[str]
"""The algorithms' names: ids, gbfs-success, gbfs-inputs, optimal, max-success, min-cost."""

_PathLike = Union[str, "os.PathLike[str]"]
_ObjectLike = Union["Object", Mapping[str, Any]]
"""A foon.Object, or a dict like a kitchen.json entry."""
_GoalLike = Union[str, _ObjectLike]
"""A label, or an object in full."""
_Cite = Union[int, Literal["itself", "cycle", "hidden"]]

class FoonError(Exception):
    """Any error of the foon library, located where it has a place."""
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]
    message: str

class ParseError(FoonError):
    """A defect in an input file: file and line (and column for JSON) say where."""
    file: str
    line: int

class FileError(FoonError):
    """A file or directory that could not be read or written."""
    file: str

class GoalError(FoonError):
    """A goal the FOON does not have, or a label naming several objects."""
    wants_full_object: bool

class UsageError(FoonError):
    """A request that cannot be carried out as made."""

class LimitError(FoonError):
    """An input or output too large for the memory or limit allowed."""

@final
class Object:
    """An object in a state, as a kitchen.json entry. Immutable, hashable."""
    def __new__(
        cls,
        label: str,
        states: Sequence[str] = ...,
        ingredients: Sequence[str] = ...,
        container: Optional[str] = None,
    ) -> "Object": ...
    @property
    def label(self) -> str: ...
    @property
    def states(self) -> List[str]: ...
    @property
    def ingredients(self) -> List[str]: ...
    @property
    def container(self) -> Optional[str]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __eq__(self, other: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Unit:
    """A functional unit of the dataset (a view): motion, inputs, outputs."""
    @property
    def id(self) -> int: ...
    @property
    def motion(self) -> str: ...
    @property
    def inputs(self) -> List[Object]: ...
    @property
    def outputs(self) -> List[Object]: ...
    @property
    def required(self) -> List[Object]: ...
    @property
    def success(self) -> float: ...
    @property
    def at(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_foon(self) -> str: ...

@disjoint_base
class Answer:
    """One goal searched with one algorithm (TaskTree, CannotMake or NotInFoon)."""
    @property
    def goal(self) -> Object: ...
    @property
    def algorithm(self) -> str: ...
    @property
    def mode(self) -> Literal["sound", "paper"]: ...
    @property
    def executable(self) -> bool: ...
    @property
    def reachable(self) -> bool: ...
    @property
    def seconds(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_json(self) -> str:
        """Exactly `foon search --format json`'s output."""
    def to_svg(self) -> str: ...
    def to_dot(self) -> str: ...
    def _repr_svg_(self) -> Optional[str]: ...
    def __bool__(self) -> bool: ...

@final
class TaskTree(Answer):
    """A task tree, checked against the kitchen."""
    @property
    def units(self) -> List[Unit]: ...
    @property
    def order(self) -> Optional[List[Unit]]: ...
    @property
    def probability(self) -> float: ...
    @property
    def depth(self) -> Optional[int]: ...
    @property
    def cost(self) -> Optional[float]: ...
    @property
    def strict(self) -> bool: ...
    @property
    def why(self) -> Optional[str]: ...
    def to_foon(self) -> str: ...
    def __len__(self) -> int: ...

@final
class Lack:
    """A unit that makes a cause's object, and the required input it lacks."""
    @property
    def unit(self) -> Unit: ...
    @property
    def motion(self) -> str: ...
    @property
    def lacks(self) -> Object: ...
    @property
    def cite(self) -> _Cite: ...
    @property
    def also(self) -> List[Tuple[Object, _Cite]]: ...

@final
class Cause:
    """An object that cannot be made, with the units that make it."""
    @property
    def object(self) -> Object: ...
    @property
    def units(self) -> List[Lack]: ...

@final
class Why:
    """Why a goal cannot be made: the typed derivation and the fewest additions."""
    @property
    def goal(self) -> Object: ...
    @property
    def causes(self) -> List[Cause]: ...
    @property
    def derivation(self) -> List[str]: ...
    @property
    def blocking(self) -> List[Object]: ...
    @property
    def additions(self) -> Optional[List[Object]]: ...
    @property
    def hidden(self) -> int: ...
    @property
    def unexplained(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...

@final
class CannotMake(Answer):
    """The goal cannot be made from this kitchen (a value; falsy)."""
    @property
    def units(self) -> List[Unit]:
        """Always empty."""
    @property
    def why(self) -> Why: ...
    @property
    def additions(self) -> Optional[List[Object]]: ...

@final
class NotInFoon(Answer):
    """An experiment's goal that the FOON does not have."""
    @property
    def units(self) -> List[Unit]:
        """Always empty."""
    @property
    def message(self) -> str: ...

_AnyAnswer = Union[TaskTree, CannotMake, NotInFoon]

@final
class Experiment:
    """Goals × algorithms, goal by goal."""
    @property
    def complete(self) -> bool: ...
    @property
    def algorithms(self) -> List[str]: ...
    @property
    def rows(self) -> List[_AnyAnswer]: ...
    def __len__(self) -> int: ...
    def __getitem__(self, index: int, /) -> _AnyAnswer: ...
    def __iter__(self) -> Iterator[_AnyAnswer]: ...
    def table(self) -> str: ...
    def to_dicts(self) -> List[Dict[str, Any]]: ...
    def to_json(self) -> str: ...
    def to_pandas(self) -> Any:
        """A pandas.DataFrame (needs pandas installed)."""

@final
class Picture:
    """A picture of some units."""
    @property
    def title(self) -> List[str]: ...
    def to_svg(self) -> str: ...
    def to_dot(self) -> str: ...
    def _repr_svg_(self) -> str: ...

@final
class PlanCheck:
    """What Dataset.check_plan found."""
    @property
    def executable(self) -> bool: ...
    @property
    def steps(self) -> List[Unit]: ...
    @property
    def repeated(self) -> int: ...
    @property
    def order(self) -> Optional[List[Unit]]: ...
    @property
    def out_of_order(self) -> Optional[Tuple[int, Object]]: ...
    def __bool__(self) -> bool: ...

@final
class Finding:
    """One defect foon.lint found."""
    @property
    def kind(self) -> str: ...
    @property
    def at(self) -> Optional[str]: ...
    @property
    def message(self) -> str: ...

@final
class LintReport:
    """What foon.lint found."""
    @property
    def findings(self) -> List[Finding]: ...
    @property
    def notes(self) -> List[str]: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

_ObjectsArg = Union[_PathLike, Sequence[_ObjectLike]]

@final
class Dataset:
    """A FOON with its kitchen, goals, motion rates and utensils; immutable, shared."""
    @staticmethod
    def load(
        path_or_dir: Optional[_PathLike] = None,
        *,
        foon: Union[_PathLike, Sequence[_PathLike], None] = None,
        kitchen: Optional[_ObjectsArg] = None,
        goals: Optional[_ObjectsArg] = None,
        motions: Union[_PathLike, Mapping[str, float], None] = None,
        utensils: Union[_PathLike, Sequence[str], None] = None,
        costs: Union[_PathLike, Mapping[str, float], None] = None,
        level: int = 3,
        skip_bad_units: bool = False,
        memory_limit: Optional[int] = None,
        identity: Literal["course", "fine"] = "course",
    ) -> "Dataset": ...
    def search(
        self, goal: _GoalLike, algorithm: str = "optimal", paper: bool = False
    ) -> Union[TaskTree, CannotMake]: ...
    def experiment(
        self,
        algorithms: Optional[Sequence[str]] = None,
        paper: bool = False,
        progress: Optional[Callable[[int, str], Any]] = None,
    ) -> Experiment: ...
    def goal(self, goal: _GoalLike) -> Object: ...
    def cannot_make(self, goal: _GoalLike) -> bool: ...
    def export_pddl(self, goal: _GoalLike, out: _PathLike, consume: bool = False) -> Dict[str, Any]: ...
    def check_plan(self, goal: _GoalLike, plan: _PathLike) -> PlanCheck: ...
    def draw(
        self,
        around: Optional[str] = None,
        radius: int = 1,
        units: Optional[str] = None,
        max_units: int = 150,
    ) -> Picture: ...
    @property
    def name(self) -> str: ...
    @property
    def goals(self) -> List[Object]: ...
    @property
    def unit_count(self) -> int: ...
    @property
    def object_count(self) -> int: ...
    @property
    def units(self) -> List[Unit]: ...
    @property
    def unknown_motions(self) -> List[str]: ...
    @property
    def skipped(self) -> List[str]: ...

load = Dataset.load
"""Loads a dataset; with no arguments the embedded example (the same as Dataset.load)."""

def merge(
    inputs: Union[_PathLike, Sequence[_PathLike]],
    out: _PathLike,
    *,
    level: int = 3,
    skip_bad_units: bool = False,
    memory_limit: Optional[int] = None,
    identity: Literal["course", "fine"] = "course",
) -> Dict[str, int]: ...

def lint(
    path_or_dir: Optional[_PathLike] = None,
    *,
    foon: Union[_PathLike, Sequence[_PathLike], None] = None,
    kitchen: Optional[_ObjectsArg] = None,
    motions: Union[_PathLike, Mapping[str, float], None] = None,
    utensils: Union[_PathLike, Sequence[str], None] = None,
    level: int = 3,
    skip_bad_units: bool = False,
    memory_limit: Optional[int] = None,
    identity: Literal["course", "fine"] = "course",
) -> LintReport: ...

def export_pddl(data: Dataset, goal: _GoalLike, out: _PathLike, consume: bool = False) -> Dict[str, Any]: ...
