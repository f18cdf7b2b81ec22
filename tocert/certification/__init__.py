"""FAR/CS-25 certification rules: every factor, speed ratio and distance rule beside its paragraph.

Modules
-------
``finding``
    :class:`~tocert.certification.finding.Finding` (value, limit, margin, pass, evidence) and the
    :class:`~tocert.certification.finding.Requirement` it checks (id, paragraph, text, source).
``evidence``
    what shows a finding: the words of the audit and the id of the report figure or table.
``speeds``
    [14CFR25] 25.107 take-off speeds and 25.149(c).
``distances``
    [14CFR25] 25.109 accelerate-stop, 25.113 take-off distance and run, the wet-runway rules.
``path``
    [14CFR25] 25.111(a) completion of the take-off, 25.121(b) second segment.
``rotation``
    [14CFR25] 25.107(e)(3)-(4) rotation variations and the tail clearance.
``far25``
    all of them in one namespace, with the catalogue of requirements.
``plausibility``
    physical bands of typical values: findings of kind ``plausibility`` (flags).
``physics``
    guards against impossible airplanes and take-offs (VR below VS1g or VMU, a gear geometry on
    which the airplane sits on its tail, a completed take-off without finite distances).

Steps ask these functions for findings; the numerical core (``dynamics/``, ``performance/``) gets
the factors as parameters and imports nothing from here.
"""
