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
    const UList<vector>& UfList,
    const UList<scalar>& KList,
    const UList<vector>& FfList,
    UList<vector>& impulseList,
    const label n
)
{
    const scalar h = 0.5*dt;
    const bool* __restrict__ frozen = g.frozen_.cdata();
    const scalar* __restrict__ invMass = g.invMass_.cdata();
    const scalar* __restrict__ invInertia = g.invInertia_.cdata();
    const vector* __restrict__ f = g.f_.cdata();
    const vector* __restrict__ torque = g.torque_.cdata();
    vector* __restrict__ v = g.v_.data();
    vector* __restrict__ x = g.x_.data();
    vector* __restrict__ omega = g.omega_.data();

    if (KList.empty())
    {
        // No fluid (K = 0, F_f = 0: the coupling lists passed empty): the
        // same numbers as below, whose drag terms are then exact zeros and
        // whose divisor is exactly 1
        for (label i = 0; i < n; ++i)
        {
            if (frozen[i])
            {
                continue;
            }
            v[i] += (h*invMass[i])*f[i];
            if (Drift)
            {
                x[i] += dt*v[i];
            }
            omega[i] += (h*invInertia[i])*torque[i];
        }
        return;
    }

    const vector* __restrict__ Uf = UfList.cdata();
    const scalar* __restrict__ KK = KList.cdata();
    const vector* __restrict__ Ff = FfList.cdata();
    vector* __restrict__ impulse = impulseList.data();

    for (label i = 0; i < n; ++i)
    {
        if (frozen[i])
        {
            continue;
        }
        const scalar hInvM = h*invMass[i];
        const scalar K = KK[i];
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
    const bool drift,
    const label nGrains
)
{
    const label n = (nGrains < 0 ? g.size() : nGrains);
    if (drift)
    {
        kick<true>(g, dt, Uf, K, Ff, impulse, n);
    }
    else
    {
        kick<false>(g, dt, Uf, K, Ff, impulse, n);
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
