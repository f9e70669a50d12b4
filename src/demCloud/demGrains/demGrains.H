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

Class
    Foam::demGrains

Group
    grpDemCloud

Description
    The per-grain fields of demCloud: one grainField declaration each (see
    grainStorage). A restart field is written into
    <time>/lagrangian/<cloud>/<file name> and read back; the derived ones
    (mass, inverse mass, inverse moment of inertia) are set from d and rho
    by setDerived. To add a per-grain field: declare it below (one line,
    its file name and options); append, compaction, sorting, the gathering
    of a decomposed cloud, read, write and the checks of what is read then
    include it. The storage order is ascending demId.

    Fields (file name: content):
    \table
        Member      | File        | Content
        id_         | demId       | grain id (key, ascending)
        origId_     | origId      | id of the grain in the initial table
        material_   | demMaterial | material index (contactMaterials)
        frozen_     | demFrozen   | frozen flag (0/1)
        d_          | d           | diameter [m], > 0
        rho_        | rho         | density [kg/m3], > 0
        x_          | demPosition | centre [m]
        v_          | U           | velocity [m/s]
        omega_      | omega       | angular velocity [rad/s]
        f_          | demForce    | contact force + gravity [N]
        torque_     | demTorque   | contact torque [N m]
        mass_       | (derived)   | rho pi d^3/6 [kg]
        invMass_    | (derived)   | 1/mass [1/kg]
        invInertia_ | (derived)   | 1/(0.4 m R^2) [1/(kg m2)]
    \endtable

SourceFiles
    demGrains.C

\*---------------------------------------------------------------------------*/

#ifndef demGrains_H
#define demGrains_H

#include "grainStorage.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class demGrains Declaration
\*---------------------------------------------------------------------------*/

class demGrains
:
    public grainStorage
{
    typedef grainFieldBase gf;

public:

    // Public Data: the per-grain fields, one line each (a structure of
    // arrays; demCloud holds them protected)

        grainField<label> id_{*this, "demId"};
        grainField<label> origId_{*this, "origId"};
        grainField<label> material_{*this, "demMaterial", gf::restart | gf::index, "material index"};
        grainField<bool> frozen_{*this, "demFrozen", gf::restart, "flag"};
        grainField<scalar> d_{*this, "d", gf::restart | gf::positive, "diameter"};
        grainField<scalar> rho_{*this, "rho", gf::restart | gf::positive, "density"};
        grainField<vector> x_{*this, "demPosition"};
        grainField<vector> v_{*this, "U"};
        grainField<vector> omega_{*this, "omega"};
        grainField<vector> f_{*this, "demForce"};
        grainField<vector> torque_{*this, "demTorque"};
        grainField<scalar> mass_{*this, "mass", gf::derived};
        grainField<scalar> invMass_{*this, "invMass", gf::derived};
        grainField<scalar> invInertia_{*this, "invInertia", gf::derived};


    // Constructors

        //- Construct empty
        demGrains() = default;


    //- Destructor
    virtual ~demGrains() = default;


    // Member Functions

        //- Number of grains
        label size() const { return x_.size(); }

        //- Set the derived fields of grain i from d and rho
        void setDerived(const label i);

        //- Set the derived fields of every grain
        void setDerived();

        //- Append a grain at rest; returns its index
        label appendGrain
        (
            const label id,
            const label origId,
            const vector& x,
            const scalar d,
            const scalar rho,
            const label material
        );

        //- Sort the grains by id
        void sortById();

        //- The ids
        const UList<label>& ids() const { return id_; }

        //- The storage index of an id (-1: none); the ids ascend
        label indexOf(const label id) const;

        //- "grain demId <id> (origId <origId>)"
        virtual string grainName(const label i) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
