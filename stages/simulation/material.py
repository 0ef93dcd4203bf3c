"""Cloth material: typed, in physical units, with per-episode randomization ranges."""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator


class ClothMaterial(BaseModel):
    """Defaults are a cotton jersey t-shirt (about 160 g/m^2 per layer)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    mass_per_area_kg_m2: float = Field(0.16, gt=0, le=2.0)
    stretch_compliance_m_per_n: float = Field(
        1e-7, ge=0, description="XPBD compliance of mesh edges (inverse stiffness)"
    )
    bend_compliance_m_per_n: float = Field(2e-3, ge=0, description="compliance of distance-2 bending springs")
    damping_per_s: float = Field(1.0, ge=0, le=50, description="velocity damping rate")
    thickness_m: float = Field(0.005, gt=0, le=0.03, description="collision distance between cloth surfaces")
    friction_static: float = Field(0.8, ge=0, le=2)
    friction_dynamic: float = Field(0.6, ge=0, le=2)
    friction_cloth: float = Field(0.5, ge=0, le=2, description="Coulomb friction between cloth surfaces")

    @model_validator(mode="after")
    def _friction_order(self) -> "ClothMaterial":
        if self.friction_dynamic > self.friction_static:
            raise ValueError("friction_dynamic must not exceed friction_static")
        return self


class MaterialRanges(BaseModel):
    """Uniform ranges [min, max] sampled per episode; compliances are sampled log-uniformly."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    mass_per_area_kg_m2: tuple[float, float] = (0.12, 0.22)
    stretch_compliance_m_per_n: tuple[float, float] = (3e-8, 3e-7)
    bend_compliance_m_per_n: tuple[float, float] = (5e-4, 8e-3)
    damping_per_s: tuple[float, float] = (0.5, 2.0)
    friction_dynamic: tuple[float, float] = (0.45, 0.7)

    def sample(self, rng: np.random.Generator, base: ClothMaterial = ClothMaterial()) -> ClothMaterial:
        def uniform(lo_hi):
            return float(rng.uniform(*lo_hi))

        def log_uniform(lo_hi):
            return float(np.exp(rng.uniform(np.log(lo_hi[0]), np.log(lo_hi[1]))))

        dynamic = uniform(self.friction_dynamic)
        return base.model_copy(
            update={
                "mass_per_area_kg_m2": uniform(self.mass_per_area_kg_m2),
                "stretch_compliance_m_per_n": log_uniform(self.stretch_compliance_m_per_n),
                "bend_compliance_m_per_n": log_uniform(self.bend_compliance_m_per_n),
                "damping_per_s": uniform(self.damping_per_s),
                "friction_dynamic": dynamic,
                "friction_static": max(base.friction_static, dynamic),
            }
        )
