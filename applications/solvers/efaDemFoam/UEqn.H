// Volume-averaged momentum predictor. The effective viscous stress is
// weighted by alpha (divergence of alpha*tau); with alpha = 1 this is
// turbulence->divDevReff(U) of pimpleFoam.

const volScalarField alphaNuEff("alphaNuEff", alpha*turbulence->nuEff());

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alpha, U) + fvm::div(phi, U)
  - fvm::Sp(fvc::ddt(alpha) + fvc::div(phi), U)
  - fvm::laplacian(alphaNuEff, U)
  - fvc::div(alphaNuEff*dev2(T(fvc::grad(U))))
 ==
    particleForce
  - fvm::Sp(particleDragCoeff, U)
  + fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    // -alpha grad(p) at cell centres (CFDEMcoupling's model A form). The
    // face-reconstructed gradient of DPMFoam was unstable on the O-grid
    // around the specimen.
    solve(UEqn == -alpha*fvc::grad(p));

    fvOptions.correct(U);
}
