import type { ScriptSpec } from '../../scripts/spec';
import { type BuildingParams, buildingMasses, buildingSystem } from './model';

/** ẍ = −a_g(t) − M⁻¹K x − M⁻¹B ẋ, with B the modal damping matrix of ζ as SimLab builds it. */
export const buildingScript: ScriptSpec<BuildingParams> = (p) => {
  const { M, B, K } = buildingSystem(p);
  const perMass = (matrix: readonly (readonly number[])[]) => matrix.map((row, i) => row.map((v) => v / M[i]![i]!));
  return {
    constants: [
      { name: 'masses', value: buildingMasses(p), note: 'm1 (roof) … m4' },
      { name: 'K', value: K, note: 'storey stiffness, two walls a storey' },
      { name: 'stiffness', value: perMass(K), note: 'M⁻¹K' },
      { name: 'damping', value: perMass(B), note: `M⁻¹B, B the modal damping for ζ = ${p.zeta} from SimLab's modes` },
      { name: 'shaking', value: p.ground === 'sine' ? p.ag : 0, note: `the ground's amplitude (ground = ${p.ground})` },
      { name: 'Omega_g', value: p.Omega_g },
      { name: 'base_stiffness', value: 2 * p.k4, note: 'the bottom storey’s two walls' },
      { name: 'x_0', value: [p.x1_0, p.x2_0, p.x3_0, p.x4_0] },
    ],
    state: [
      { name: 'x', size: 4, initial: 'x_0', rate: 'v' },
      {
        name: 'v',
        size: 4,
        initial: '0 * x_0',
        rate: '-shaking * sin(Omega_g * t) - matmul(stiffness, x) - matmul(damping, v)',
      },
    ],
    observables: [
      'dot(masses, v^2) / 2 + dot(x, matmul(K, x)) / 2',
      'base_stiffness * x[4]',
      'x[1] - x[2]',
      'x[2] - x[3]',
      'x[3] - x[4]',
      'x[4]',
    ],
  };
};
