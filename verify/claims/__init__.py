"""The registry of the paper's claims and their checks, one module per section.

Importing this package registers every claim in :data:`REGISTRY`.
"""

from .base import ERRATA_VERDICTS, REGISTRY, VERDICTS, Claim, Outcome  # noqa: F401
from . import sec_system  # noqa: F401  (registers)
from . import sec_wrinkle  # noqa: F401
from . import sec_exact  # noqa: F401
from . import sec_wrinkle_modes  # noqa: F401
from . import sec_fold  # noqa: F401
from . import sec_fold_branch  # noqa: F401
from . import sec_appendix_a  # noqa: F401
from . import sec_transition  # noqa: F401
from . import sec_appendix_b  # noqa: F401
from . import sec_stability  # noqa: F401
from . import sec_definitions  # noqa: F401
from . import sec_numerics  # noqa: F401
from . import sec_singular  # noqa: F401
from . import sec_bvp_figures  # noqa: F401
from . import sec_figures  # noqa: F401
from . import pending  # noqa: F401
