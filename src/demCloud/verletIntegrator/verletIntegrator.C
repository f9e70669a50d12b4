/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

\*---------------------------------------------------------------------------*/

#include "verletIntegrator.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<bool Drift>
void Foam::verletIntegrator::kick
(
    demGrains& g,
    const scalar dt,
    const UList<vector>& Uf,
    const UList<scalar>& KList,
    const UList<vector>& Ff,
    UList<vector>& impulse
)
{
    const label n = g.size();
    const scalar h = 0.5*dt;
    const UList<bool>& frozen = g.frozen_;
    const UList<scalar>& invMass = g.invMass_;
    const UList<scalar>& invInertia = g.invInertia_;
    const UList<vector>& f = g.f_;
    const UList<vector>& torque = g.torque_;
    UList<vector>& v = g.v_;
    UList<vector>& x = g.x_;
    UList<vector>& omega = g.omega_;

    for (label i = 0; i < n; ++i)
    {
        if (frozen[i])
        {
            continue;
        }
        const scalar hInvM = h*invMass[i];
        const scalar K = KList[i];
        const vector vNew
        (
            (v[i] + hInvM*(f[i] + Ff[i] + K*Uf[i]))/(1 + hInvM*K)
        );
        impulse[i] += h*(K*(Uf[i] - vNew) + Ff[i]);
        v[i] = vNew;
        if (Drift)
        {
            x[i] += dt*vNew;
        }
        omega[i] += (h*invInertia[i])*torque[i];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::verletIntegrator::halfKick
(
    demGrains& g,
    const scalar dt,
    const UList<vector>& Uf,
    const UList<scalar>& K,
    const UList<vector>& Ff,
    UList<vector>& impulse,
    const bool drift
)
{
    if (drift)
    {
        kick<true>(g, dt, Uf, K, Ff, impulse);
    }
    else
    {
        kick<false>(g, dt, Uf, K, Ff, impulse);
    }
}


void Foam::verletIntegrator::drift
(
    demGrains& g,
    const scalar dt,
    const labelUList& moved
)
{
    for (const label i : moved)
    {
        g.x_[i] += dt*g.v_[i];
    }
}


// ************************************************************************* //
