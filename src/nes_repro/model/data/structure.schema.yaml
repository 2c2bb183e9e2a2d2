# JSON Schema (draft 2020-12, written in YAML) of a structure file for `nes-repro design`.
# The checks that a schema cannot express (matrix shapes against N, positive definite
# mass, expressions) are done by nes_repro.structure_io after this schema has passed.
# docs/design.md explains every key.
$schema: "https://json-schema.org/draft/2020-12/schema"
$id: "https://nes-repro/structure.schema.yaml"
title: nes-repro structure file
description: >
  Linear N-DOF primary structure M~ x'' + C~(sigma) x' + K~(sigma) x = 0 (eq:systini) whose
  damping and stiffness entries are polynomials in the bifurcation parameter sigma, and the
  attachment of a purely cubic NES (eq:systprotec0).
type: object
additionalProperties: false
required: [parameter, mass, damping, stiffness, nes]
properties:
  name:
    description: Short name of the structure (used for output file names).
    type: string
    pattern: "^[A-Za-z0-9_.-]+$"
  description:
    type: string
  parameter:
    description: The bifurcation parameter sigma.
    type: object
    additionalProperties: false
    required: [name, range]
    properties:
      name:
        description: Identifier used for sigma in the expressions (e.g. Theta).
        $ref: "#/$defs/identifier"
      range:
        description: Interval [lo, hi] of sigma scanned for the first Hopf point.
        type: array
        items: {type: number}
        minItems: 2
        maxItems: 2
  constants:
    description: >
      Named numbers usable in the expressions; each a number or an expression of the
      constants above it (e.g. 1/3, 2*l).
    type: object
    propertyNames: {$ref: "#/$defs/identifier"}
    additionalProperties: {$ref: "#/$defs/constant"}
  placement:
    description: >
      Placement parameters of the NES: constants of the file (their value there is the
      default) that `nes-repro design --vary NAME=LO:HI` may vary, each with a continuous
      range or a list of discrete values.
    type: object
    propertyNames: {$ref: "#/$defs/identifier"}
    additionalProperties:
      type: object
      additionalProperties: false
      properties:
        range:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
        values:
          type: array
          items: {type: number}
          minItems: 1
        description: {type: string}
      oneOf:
        - required: [range]
        - required: [values]
  dofs:
    description: Names of the N degrees of freedom.
    type: array
    items: {type: string}
    minItems: 1
  mass:
    description: Mass matrix M~ (N x N, independent of sigma, symmetric positive definite).
    $ref: "#/$defs/matrix"
  damping:
    description: Damping matrix C~(sigma) (N x N), each entry a polynomial in sigma.
    $ref: "#/$defs/matrix"
  stiffness:
    description: Stiffness matrix K~(sigma) (N x N), each entry a polynomial in sigma.
    $ref: "#/$defs/matrix"
  cubic:
    description: >
      Optional rescaled cubic stiffnesses xi_i of the primary (terms xi~_i x~_i^3 with
      xi~ = eps xi); used by the full-order simulations only.
    type: array
    items: {$ref: "#/$defs/constant"}
    minItems: 1
  nes:
    description: Attachment and default parameters of the NES.
    type: object
    additionalProperties: false
    required: [A, B_tilde]
    properties:
      A:
        description: Row influence vector, relative NES displacement w = h - A x.
        $ref: "#/$defs/vector"
      B_tilde:
        description: Column influence vector of the NES force on the primary.
        $ref: "#/$defs/vector"
      m_h:
        description: Rescaled NES mass (m~_h = eps m_h).
        type: number
        exclusiveMinimum: 0
      xi_h:
        description: NES cubic stiffness k_h = k~_h / m_h.
        type: number
        exclusiveMinimum: 0
      coupling:
        description: >
          lagrangian (default; B~ = A^T is checked) or non-lagrangian (B~ chosen freely:
          the NES force acts elsewhere than where its displacement is measured).
        enum: [lagrangian, non-lagrangian]
      mu_range:
        description: Interval of mu = eta_h / omega searched for the optimum, inside (0, 1/sqrt(3)).
        type: array
        items: {type: number}
        minItems: 2
        maxItems: 2
$defs:
  identifier:
    type: string
    pattern: "^[A-Za-z_][A-Za-z0-9_]*$"
  constant:
    description: A number or an expression string of the constants.
    type: [number, string]
  entry:
    description: >
      A number, a list of polynomial coefficients in increasing powers of sigma
      ([c0, c1, c2] means c0 + c1 sigma + c2 sigma^2), or an expression string in sigma and
      the constants using + - * / ** and parentheses.
    oneOf:
      - type: number
      - type: string
      - type: array
        items: {type: number}
        minItems: 1
  vector:
    type: array
    items: {$ref: "#/$defs/constant"}
    minItems: 1
  matrix:
    type: array
    minItems: 1
    items:
      type: array
      minItems: 1
      items: {$ref: "#/$defs/entry"}
