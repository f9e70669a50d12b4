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

#include "demGrains.H"
#include "mathematicalConstants.H"
#include "ListOps.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demGrains::setDerived(const label i)
{
    const scalar R = 0.5*d_[i];
    mass_[i] = rho_[i]*constant::mathematical::pi*pow3(d_[i])/6;
    invMass_[i] = 1/mass_[i];
    invInertia_[i] = 1/(0.4*mass_[i]*R*R);
}


void Foam::demGrains::setDerived()
{
    forAll(x_, i)
    {
        setDerived(i);
    }
}


Foam::label Foam::demGrains::appendGrain
(
    const label id,
    const label origId,
    const vector& x,
    const scalar d,
    const scalar rho,
    const label material
)
{
    const label i = appendZeroGrain();
    id_[i] = id;
    origId_[i] = origId;
    material_[i] = material;
    d_[i] = d;
    rho_[i] = rho;
    x_[i] = x;
    setDerived(i);
    return i;
}


void Foam::demGrains::sortById()
{
    labelList order;
    sortedOrder(id_, order);
    reorderGrains(order);
}


Foam::label Foam::demGrains::indexOf(const label id) const
{
    const auto it = std::lower_bound(id_.begin(), id_.end(), id);
    return (it != id_.end() && *it == id) ? label(it - id_.begin()) : -1;
}


Foam::string Foam::demGrains::grainName(const label i) const
{
    return
        "grain demId " + Foam::name(id_[i]) + " (origId "
      + Foam::name(origId_[i]) + ")";
}


// ************************************************************************* //
