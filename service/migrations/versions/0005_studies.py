"""Studies (issue 11): sweeps, sensitivities, comparisons and optimisations, and their points.

Revision ID: 0005
Revises: 0004
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def _time(name: str, nullable: bool = False) -> sa.Column[object]:
    return sa.Column(name, sa.DateTime(timezone=True), nullable=nullable)


def upgrade() -> None:
    op.create_table(
        "study",
        sa.Column("pk", sa.Integer, primary_key=True),
        sa.Column("id", sa.String(32), nullable=False),
        sa.Column("team_pk", sa.Integer, sa.ForeignKey("team.pk"), nullable=False),
        sa.Column("kind", sa.String(16), nullable=False),
        sa.Column("name", sa.String(200), nullable=False),
        sa.Column("status", sa.String(16), nullable=False),
        sa.Column("document", sa.Text, nullable=False),
        sa.Column("design_id", sa.String(32), nullable=True),
        sa.Column("design_version", sa.Integer, nullable=True),
        sa.Column("n_points", sa.Integer, nullable=False),
        sa.Column("n_done", sa.Integer, nullable=False),
        sa.Column("n_failed", sa.Integer, nullable=False),
        sa.Column("progress", sa.Float, nullable=False),
        sa.Column("idempotency_key", sa.String(200), nullable=True),
        sa.Column("request_hash", sa.String(64), nullable=False),
        sa.Column("cancel_requested", sa.Boolean, nullable=False),
        sa.Column("attempts", sa.Integer, nullable=False),
        sa.Column("error", sa.Text, nullable=True),
        sa.Column("result", sa.Text, nullable=True),
        _time("created_at"),
        _time("started_at", nullable=True),
        _time("finished_at", nullable=True),
        sa.UniqueConstraint("team_pk", "idempotency_key", name="uq_study_team_idempotency"),
    )
    op.create_index("ix_study_id", "study", ["id"], unique=True)
    op.create_index("ix_study_team_pk", "study", ["team_pk"])
    op.create_index("ix_study_kind", "study", ["kind"])
    op.create_index("ix_study_status", "study", ["status"])
    op.create_table(
        "study_point",
        sa.Column("study_pk", sa.Integer, sa.ForeignKey("study.pk", ondelete="CASCADE"), primary_key=True),
        sa.Column("idx", sa.Integer, primary_key=True),  # the primary key: each point stored once
        sa.Column("attempt", sa.Integer, nullable=False),
        sa.Column("status", sa.String(16), nullable=False),
        sa.Column("values", sa.Text, nullable=False),
        sa.Column("metrics", sa.Text, nullable=False),
        sa.Column("properties", sa.Text, nullable=False),
        sa.Column("stability", sa.Text, nullable=True),
        sa.Column("error", sa.Text, nullable=True),
        sa.Column("elapsed_s", sa.Float, nullable=False),
        sa.Column("trajectory", sa.LargeBinary, nullable=True),
        sa.Column("plot_data", sa.LargeBinary, nullable=True),
    )


def downgrade() -> None:
    op.drop_table("study_point")
    op.drop_table("study")
